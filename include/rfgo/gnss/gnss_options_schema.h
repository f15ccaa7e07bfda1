#pragma once
/// @file gnss_options_schema.h
/// The keys of the GNSS options (see common/options_schema.h): measurement model, variances, troposphere,
/// single-point positioning and ephemeris selection. In config/rfgo.yaml they form the `gnss` section.

#include <string>

#include "rfgo/common/options_schema.h"
#include "rfgo/gnss/carrier_phase.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/measurement_model.h"
#include "rfgo/gnss/satellite_id.h"
#include "rfgo/gnss/spp.h"

namespace rfgo::gnss {

inline const schema::Choices<Constellation>& constellationChoices() {
  static const schema::Choices<Constellation> kChoices{
      {"GPS", Constellation::kGps},      {"GLONASS", Constellation::kGlonass}, {"Galileo", Constellation::kGalileo},
      {"BeiDou", Constellation::kBeidou}, {"QZSS", Constellation::kQzss},      {"SBAS", Constellation::kSbas},
      {"NavIC", Constellation::kNavic},  {"G", Constellation::kGps},           {"R", Constellation::kGlonass},
      {"E", Constellation::kGalileo},    {"C", Constellation::kBeidou},        {"J", Constellation::kQzss},
      {"S", Constellation::kSbas},       {"I", Constellation::kNavic}};
  return kChoices;
}

inline const schema::Choices<IonosphereModelSource>& ionosphereSourceChoices() {
  static const schema::Choices<IonosphereModelSource> kChoices{{"native", IonosphereModelSource::kNative},
                                                               {"gps_for_all", IonosphereModelSource::kGpsForAll}};
  return kChoices;
}

template <typename Visitor>
void visit(Visitor& v, MeasurementVarianceOptions& o) {
  using schema::Range;
  v.number("constant_std_m", o.constant_std_m, "a [m]", Range::nonNegative());
  v.number("elevation_std_m", o.elevation_std_m, "b [m]", Range::nonNegative());
  v.number("elevation_exponent", o.elevation_exponent, "p (1: RTKLIB's 1/sin E, 2: 1/sin^2 E)", Range::positive());
  v.number("cn0_std_m", o.cn0_std_m, "c [m], the C/N0 term at C = C_ref", Range::nonNegative());
  v.number("cn0_reference_dbhz", o.cn0_reference_dbhz, "C_ref [dB-Hz]");
  v.number("glonass_factor", o.glonass_factor, "k_sys for GLONASS", Range::positive());
  v.number("sbas_factor", o.sbas_factor, "k_sys for SBAS", Range::positive());
  v.flag("include_ephemeris_variance", o.include_ephemeris_variance, "add the broadcast URA / SISA");
  v.number("code_bias_std_m", o.code_bias_std_m, "TGD/DCB error [m]", Range::nonNegative());
  v.number("ionosphere_model_fraction", o.ionosphere_model_fraction, "broadcast-ionosphere error / delay",
           Range::nonNegative());
  v.number("troposphere_model_std_m", o.troposphere_model_std_m, "zenith troposphere model error [m]", Range::nonNegative());
  v.number("doppler_constant_std_m_per_s", o.doppler_constant_std_m_per_s, "d_0 [m/s]", Range::nonNegative());
  v.number("doppler_elevation_std_m_per_s", o.doppler_elevation_std_m_per_s, "d_E [m/s]", Range::nonNegative());
  v.number("doppler_cn0_std_m_per_s", o.doppler_cn0_std_m_per_s, "d_C [m/s]", Range::nonNegative());
  v.number("doppler_std_hz", o.doppler_std_hz, "> 0: constant Doppler sigma in Hz instead of d_0, d_E, d_C [Hz]",
           Range::nonNegative());
  v.degrees("minimum_elevation_deg", o.minimum_elevation_rad, "floor on E in the variance [deg]", Range::between(0.0, 90.0));
}

template <typename Visitor>
void visit(Visitor& v, TroposphereOptions& o) {
  v.number("relative_humidity", o.relative_humidity, "of the standard atmosphere", schema::Range::between(0.0, 1.0));
  v.flag("zero_outside_heights", o.zero_outside_heights, "RTKLIB: no delay below -100 m or above 10 km");
}

template <typename Visitor>
void visit(Visitor& v, KlobucharCoefficients& o) {
  v.flag("valid", o.valid, "false: no correction without broadcast coefficients");
  v.numberList("alpha", o.alpha.data(), o.alpha.size(), "alpha_0..3 [s, s/semicircle, s/semicircle^2, s/semicircle^3]");
  v.numberList("beta", o.beta.data(), o.beta.size(), "beta_0..3 [s, s/semicircle, s/semicircle^2, s/semicircle^3]");
}

/// A section with one list of RINEX 3 signal codes per constellation, keyed by its letter (G, R, E, C, J, S, I).
template <typename Visitor>
void visitCodesPerConstellation(Visitor& v, const std::string& key, const std::string& comment,
                                std::array<std::vector<std::string>, kConstellationCount>& codes) {
  v.section(key, comment, [&](auto& section) {
    for (int c = 0; c < kConstellationCount; ++c) {
      const Constellation constellation = static_cast<Constellation>(c);
      section.textList(std::string(1, constellationLetter(constellation)), codes[c], constellationName(constellation));
    }
  });
}

/// The measurement-model keys, written into the enclosing section (`gnss`).
template <typename Visitor>
void visit(Visitor& v, MeasurementModelOptions& o) {
  using schema::Range;
  v.choiceSet("constellations", o.enabled_constellations, "constellations used", constellationChoices());
  v.check(std::find(o.enabled_constellations.begin(), o.enabled_constellations.end(), true) != o.enabled_constellations.end(),
          "constellations", "must name at least one constellation");
  visitCodesPerConstellation(v, "signal_priority", "RINEX 3 codes per constellation, first present is used",
                             o.signal_priority);
  v.flag("allow_signal_fallback", o.allow_signal_fallback,
         "use another band (signal_fallback) when no signal_priority code has a pseudorange (one receiver clock for both)");
  visitCodesPerConstellation(v, "signal_fallback",
                             "RINEX 3 codes of other bands per constellation, tried only with allow_signal_fallback",
                             o.signal_fallback);
  v.flag("rtklib_compatible_sagnac_rate", o.rtklib_compatible_sagnac_rate,
         "RTKLIB 2.4.3's Sagnac range-rate sign (for agreement with RTKLIB only; not the derivative of the range)");
  v.degrees("elevation_mask_deg", o.elevation_mask_rad, "satellites below are not used [deg]", Range::between(0.0, 90.0));
  v.number("minimum_cn0_dbhz", o.minimum_cn0_dbhz, "C/N0 mask, 0: none [dB-Hz]", Range::nonNegative());
  v.flag("ionosphere", o.apply_ionosphere, "broadcast Klobuchar correction");
  v.choice("ionosphere_source", o.ionosphere_source,
           "native: BDS Klobuchar for BeiDou, GPS for the others; gps_for_all: RTKLIB 2.4.3", ionosphereSourceChoices());
  schema::nested(v, "fallback_gps_klobuchar", "GPS Klobuchar set used when the navigation data has none",
                 o.fallback_gps_klobuchar);
  v.flag("troposphere", o.apply_troposphere, "Saastamoinen correction, standard atmosphere");
  schema::nested(v, "troposphere_model", "Saastamoinen model", o.troposphere);
  v.integer("transmit_time_iterations", o.transmit_time_iterations, "iterations of t_tx = t_rx - P/c - dt_sat(t_tx)",
            Range::between(1, 20));
  schema::nested(v, "variance",
                 "sigma^2 = k_sys^2 (a^2 + b^2/sin(E)^p) + c^2 10^((C_ref - C/N0)/10) + URA^2 + bias^2 + iono + tropo",
                 o.variance);
}

/// The single-point-positioning keys, written into the enclosing section (`gnss`).
template <typename Visitor>
void visit(Visitor& v, SppOptions& o) {
  using schema::Range;
  visit(v, o.measurement);
  v.flag("raim_fde", o.enable_raim_fde, "chi-square RAIM fault detection and exclusion in single-point positioning");
  v.number("raim_false_alarm_probability", o.raim_false_alarm_probability, "of the chi-square test",
           Range{0.0, 1.0, true, true, false});
  v.integer("raim_max_exclusions", o.raim_max_exclusions, "satellites RAIM may exclude per epoch", Range::atLeast(0));
  static const schema::Choices<SppRobustKernel> kIrlsKernels{
      {"none", SppRobustKernel::kNone}, {"huber", SppRobustKernel::kHuber}, {"cauchy", SppRobustKernel::kCauchy}};
  v.choice("irls_kernel", o.irls_kernel,
           "robust single-point solution: iteratively reweighted least squares kernel (none: the paper's plain WLS)",
           kIrlsKernels);
  v.number("irls_threshold", o.irls_threshold, "IRLS kernel scale [whitened residual]", Range::positive());
  v.integer("irls_iterations", o.irls_iterations, "IRLS re-weightings at most", Range::atLeast(1));
  v.number("irls_convergence_m", o.irls_convergence_m, "IRLS stops when the position moves less [m]", Range::positive());
  v.section("spp", "the single-point solver", [&](auto& spp) {
    spp.integer("max_iterations", o.max_iterations, "Gauss-Newton iterations", Range::atLeast(1));
    spp.number("convergence_threshold_m", o.convergence_threshold_m, "stop when |dx| is below [m]", Range::positive());
    spp.flag("qzss_shares_gps_clock", o.qzss_shares_gps_clock, "QZSS uses the GPS receiver clock");
    spp.flag("solve_velocity", o.solve_velocity, "Doppler velocity and clock drift");
    spp.numberList("default_initial_position_m", o.default_initial_position_m.data(), 3,
                   "ECEF start without a prior fix (0: the Earth's centre) [m]");
  });
}

template <typename Visitor>
void visit(Visitor& v, EphemerisSelectionOptions& o) {
  using schema::Range;
  v.number("gps_max_age_s", o.gps_max_age_s, "GPS |t - toe| limit without a fit interval [s]", Range::positive());
  v.number("qzss_max_age_s", o.qzss_max_age_s, "QZSS |t - toe| limit without a fit interval [s]", Range::positive());
  v.number("galileo_max_age_s", o.galileo_max_age_s, "Galileo |t - toe| limit [s]", Range::positive());
  v.number("beidou_max_age_s", o.beidou_max_age_s, "BeiDou |t - toe| limit [s]", Range::positive());
  v.number("glonass_max_age_s", o.glonass_max_age_s, "GLONASS |t - tb| limit [s]", Range::positive());
  v.flag("use_fit_interval", o.use_fit_interval, "GPS/QZSS: half the broadcast fit interval replaces the limit");
  v.flag("allow_unhealthy", o.allow_unhealthy, "use satellites flagged unhealthy");
  v.flag("check_gps_iode_iodc", o.check_gps_iode_iodc, "reject GPS/QZSS ephemerides with IODE != IODC mod 256");
  v.flag("require_transmitted", o.require_transmitted, "real time: only ephemerides transmitted before the epoch");
  v.flag("prefer_galileo_inav", o.prefer_galileo_inav, "prefer I/NAV over F/NAV");
  v.flag("prefer_gps_lnav", o.prefer_gps_lnav, "GPS/QZSS: prefer LNAV over CNAV (L2C/L5) ephemerides");
  v.number("glonass_integration_step_s", o.glonass_integration_step_s, "RK4 step of the GLONASS orbit [s]",
           Range::positive());
}

template <typename Visitor>
void visit(Visitor& v, CycleSlipOptions& o) {
  using schema::Range;
  v.flag("use_loss_of_lock_indicator", o.use_loss_of_lock_indicator, "no pair when the receiver's loss-of-lock bit is set");
  v.flag("reject_half_cycle_ambiguous", o.reject_half_cycle_ambiguous,
         "no pair when either phase has an unresolved half-cycle ambiguity");
  v.number("doppler_floor_m", o.doppler_floor_m,
           "Doppler check: largest phase change the mean Doppler does not explain, at dt -> 0 [m]", Range::positive());
  v.number("doppler_rate_m_per_s", o.doppler_rate_m_per_s, "... growing by this per second of interval [m/s]",
           Range::atLeast(0.0));
  v.number("geometry_free_threshold_m", o.geometry_free_threshold_m,
           "two carriers: largest change of lambda1 phi1 - lambda2 phi2 [m]", Range::positive());
  v.number("melbourne_wubbena_threshold_cycles", o.melbourne_wubbena_threshold_cycles,
           "two carriers: largest change of the Melbourne-Wuebbena combination [wide-lane cycles]", Range::positive());
  v.number("maximum_interval_s", o.maximum_interval_s, "longer keyframe intervals give no TDCP factor [s]",
           Range::positive());
}

}  // namespace rfgo::gnss
