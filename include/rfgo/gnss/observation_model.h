#pragma once
/// @file observation_model.h
/// THE GNSS observation model of rfgo: the modelled range with its Sagnac term, the range rate, their
/// gradients with respect to the receiver states, and the corrected pseudorange / range rate that a
/// measurement turns into. Single-point positioning (spp.h), the measurement preparation
/// (measurement_model.h), the simulator (sim/gnss_simulator.h) and the estimator's factors all call these
/// functions; nothing else writes the range, the Sagnac term or the range rate.
///
/// Frames: the satellite state s, v_s is the one at transmission time, in the Earth-fixed frame of that
/// instant (satellite_orbit.h); the receiver state r, v_r is in ECEF at reception.
///
/// Range (IS-GPS-200 20.3.3.4.3.4, the first-order form of the Earth rotation Omega_e during the flight):
///   rho = |s - r| + Sagnac,   Sagnac = Omega_e / c (s_x r_y - s_y r_x)
///   d rho / d r = -(s - r)/|s - r| + Omega_e / c (-s_y, s_x, 0)
/// (the exact rotation of s by Omega_e tau differs by < 1 mm.)
///
/// Range rate: the time derivative of rho along s(t), r(t), with u = (s - r)/|s - r|:
///   rho_dot = u . (v_s - v_r) + Omega_e / c (v_sx r_y + s_x v_ry - v_sy r_x - s_y v_rx)
///   d rho_dot / d r   = -(dv - u (u . dv)) / |s - r| + Omega_e / c (-v_sy, v_sx, 0),  dv = v_s - v_r
///   d rho_dot / d v_r = -u + Omega_e / c (-s_y, s_x, 0)
/// Neglected: the light-time rate (the satellite position is taken at t_rx - tau with tau changing at
/// rho_dot / c), below |u . v_s| |rho_dot| / c < 3 mm/s, far under the Doppler noise.
///
/// RTKLIB 2.4.3 (rtkpos.c resdop) writes the Sagnac rate with the opposite sign,
///   Omega_e / c (v_sy r_x + s_y v_rx - v_sx r_y - s_x v_ry),
/// which is not the derivative of its own range term (geodist); SagnacRateForm::kRtklib243 reproduces it for
/// the RTKLIB agreement test only (SppOptions::rtklibCompatible()).
///
/// Corrected measurements (dt_sat the satellite clock with group delay [s], I and T the modelled delays [m]):
///   corrected pseudorange  = P + c dt_sat - I - T           =  rho + c dt_rx          + noise
///   range rate from Doppler = -c D / f
///   corrected range rate   = -c D / f + c d(dt_sat)/dt       =  rho_dot + c d(dt_rx)/dt + noise
///   corrected carrier phase = lambda phi + c dt_sat + I - T   =  rho + c dt_rx + lambda N + noise

#include <Eigen/Core>

#include <cstdint>

namespace rfgo::gnss {

/// Which Sagnac range-rate term the range-rate model uses.
enum class SagnacRateForm : std::uint8_t {
  kTimeDerivative,  ///< the time derivative of the Sagnac range term (default, physically consistent)
  kRtklib243,       ///< RTKLIB 2.4.3's sign (for the RTKLIB agreement test only)
};

/// Sagnac range term Omega_e / c (s_x r_y - s_y r_x) [m].
double sagnacCorrectionM(const Eigen::Vector3d& satellite_ecef_m, const Eigen::Vector3d& receiver_ecef_m);

/// Modelled range |s - r| + Sagnac [m]; `gradient_receiver_position` (optional) gets d rho / d r [-].
double modelledRangeM(const Eigen::Vector3d& satellite_ecef_m, const Eigen::Vector3d& receiver_ecef_m,
                      Eigen::Vector3d* gradient_receiver_position = nullptr);

/// Signal flight time rho / c [s] of the modelled range.
double signalFlightTimeS(const Eigen::Vector3d& satellite_ecef_m, const Eigen::Vector3d& receiver_ecef_m);

/// Modelled range rate [m/s] (see the file comment) and, optionally, its gradients with respect to the
/// receiver position [1/s] and velocity [-].
double modelledRangeRateMPerS(const Eigen::Vector3d& satellite_ecef_m, const Eigen::Vector3d& satellite_velocity_m_per_s,
                              const Eigen::Vector3d& receiver_ecef_m, const Eigen::Vector3d& receiver_velocity_m_per_s,
                              Eigen::Vector3d* gradient_receiver_position = nullptr,
                              Eigen::Vector3d* gradient_receiver_velocity = nullptr,
                              SagnacRateForm form = SagnacRateForm::kTimeDerivative);

/// P + c dt_sat - I - T [m] (satellite clock with the group delay applied, in seconds).
double correctedPseudorangeM(double pseudorange_m, double satellite_clock_s, double ionosphere_delay_m,
                             double troposphere_delay_m);

/// lambda phi + c dt_sat + I - T [m] (lambda = c / f): the carrier phase in metres with the satellite clock and
/// the modelled delays removed, which equals rho + c dt_rx + lambda N + noise (carrier_phase.h); the phase is
/// advanced by the ionosphere where the code is delayed.
double correctedCarrierPhaseM(double phase_cycles, double frequency_hz, double satellite_clock_s,
                              double ionosphere_delay_m, double troposphere_delay_m);

/// Range rate -c D / f [m/s] of a Doppler D [Hz] on a carrier f [Hz].
double rangeRateFromDopplerMPerS(double doppler_hz, double frequency_hz);

/// The inverse: Doppler [Hz] of a range rate [m/s] on a carrier f [Hz].
double dopplerFromRangeRateHz(double range_rate_m_per_s, double frequency_hz);

/// -c D / f + c d(dt_sat)/dt [m/s].
double correctedRangeRateMPerS(double doppler_hz, double frequency_hz, double satellite_clock_drift_s_per_s);

}  // namespace rfgo::gnss
