window_size: 20
robust:
  ? - pseudorange
  : {alpha: 1}
