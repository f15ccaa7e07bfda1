#pragma once
/// @file token_bucket.h
/// A rate limiter on a caller's clock: a bucket of `capacity` tokens refilled at `rate_per_s`; spend() takes
/// the cost of one action when the bucket holds it. Used by rfgo_node to bound the CPU of its IMU-rate output
/// (cost = IMU samples integrated). Deterministic: the clock is an argument.

namespace rfgo {

class TokenBucket {
 public:
  /// A full bucket of `rate_per_s` tokens (one second's worth), refilled at `rate_per_s` [1/s].
  explicit TokenBucket(double rate_per_s) : rate_per_s_(rate_per_s), tokens_(rate_per_s) {}

  /// Refills for the time since the last call (`now_s`, any monotonic clock [s]) and takes `cost` tokens if the
  /// bucket holds them; false (nothing taken) otherwise.
  bool spend(double now_s, double cost) {
    if (have_time_ && now_s > last_s_) tokens_ += (now_s - last_s_) * rate_per_s_;
    if (tokens_ > rate_per_s_) tokens_ = rate_per_s_;
    if (!have_time_ || now_s > last_s_) last_s_ = now_s;
    have_time_ = true;
    if (tokens_ < cost) return false;
    tokens_ -= cost;
    return true;
  }
  double tokens() const { return tokens_; }

 private:
  double rate_per_s_;
  double tokens_;
  double last_s_ = 0.0;
  bool have_time_ = false;
};

}  // namespace rfgo
