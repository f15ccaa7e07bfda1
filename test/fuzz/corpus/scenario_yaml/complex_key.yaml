start: {gps_week: 2300, gps_tow_s: 352800}
origin: {lat_deg: 22.3, lon_deg: 114.17, height_m: 10}
route:
  segments:
    - stop: 5
      ? - turn: {angle_deg: 90, radius_m: 10, speed_kmh: 10}
      : 3
