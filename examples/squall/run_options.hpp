#pragma once
/// \file
/// \brief What the command line adds to a case for a run.

#include <array>
#include <complex>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace squall::program {

/// \brief The scalar inputs of a case that a complex step can ride on, in the solve's
/// scalar T: the program fills them from the case (and, for the airplane, from its
/// trim), a sensitivity run adds i h to the one it differentiates by, and the solve
/// reads every input from here. Another input is one more member and one more row of
/// sensitivity_inputs.
template <class T>
struct case_scalars {
  T alpha{0.0};           ///< [flow] alpha_deg, in radians
  T mach{0.0};            ///< [flow] mach
  T gust_amplitude{0.0};  ///< W0 / V_inf of the case's gust (amplitude, amplitude_mps, the design gust)
  T mass_kg{0.0};         ///< the airplane's mass ([dynamics] mass_kg, or Eq. 11's from the trim)
  T pitch_frequency_hz{0.0};  ///< the pitch spring's frequency (plunge-pitch)
  T mode_frequency_hz{0.0};   ///< the natural frequency f_i of elastic mode run_options::mode (dof = "modal")
};

/// \brief The case inputs `squall cla --wrt NAME` takes the complex step in. `key` names
/// the case key, `suffix` the summary.json keys (steady: CL<suffix>, CD<suffix>,
/// CM<suffix>; unsteady: sensitivity.csv's d<column>_d<name>), `per` the unit of the
/// derivative, `field` the member of case_scalars that carries the step, `unsteady`
/// whether it is an input of the coupled response (an unsteady case, direct coupling)
/// rather than of the steady flow, `indexed` whether the name takes the mode, NAME:N
/// (mode_frequency:N: elastic mode N, 1-based).
enum class sensitivity_input { alpha, mach, gust_amplitude, mass, pitch_frequency, mode_frequency };
struct sensitivity_row {
  std::string_view name;
  sensitivity_input input;
  std::string_view key, suffix, per;
  std::complex<double> case_scalars<std::complex<double>>::* field;
  bool unsteady;
  bool indexed = false;
};
using complex_scalars = case_scalars<std::complex<double>>;
inline constexpr std::array<sensitivity_row, 6> sensitivity_inputs{{
    {"alpha", sensitivity_input::alpha, "[flow] alpha_deg", "alpha", "per radian", &complex_scalars::alpha, false},
    {"mach", sensitivity_input::mach, "[flow] mach", "mach", "per unit Mach number", &complex_scalars::mach, false},
    {"gust_amplitude", sensitivity_input::gust_amplitude, "[gust] amplitude", "gust_amplitude",
     "per unit W0 / V_inf", &complex_scalars::gust_amplitude, true},
    {"mass", sensitivity_input::mass, "[dynamics] mass_kg", "mass", "per kg", &complex_scalars::mass_kg, true},
    {"pitch_frequency", sensitivity_input::pitch_frequency, "[dynamics] pitch_frequency_hz", "pitch_frequency",
     "per Hz", &complex_scalars::pitch_frequency_hz, true},
    {"mode_frequency", sensitivity_input::mode_frequency, "[dynamics] modes: frequency_hz", "mode_frequency", "per Hz",
     &complex_scalars::mode_frequency_hz, true, true},
}};
inline const sensitivity_row& sensitivity_of(sensitivity_input in) {
  for (const auto& r : sensitivity_inputs)
    if (r.input == in) return r;
  return sensitivity_inputs[0];
}
/// \brief The names of the table, "alpha, mach, ... or mode_frequency:N" (usage and errors).
inline std::string sensitivity_names() {
  std::string s;
  for (std::size_t i = 0; i < sensitivity_inputs.size(); ++i)
    s += (i == 0 ? "" : i + 1 == sensitivity_inputs.size() ? " or " : ", ") + std::string(sensitivity_inputs[i].name) +
         (sensitivity_inputs[i].indexed ? ":N" : "");
  return s;
}

/// \brief Options of `squall run` / `squall cla` that are not in the case file.
struct run_options {
  std::filesystem::path out_dir;                 ///< prepared (exists; empty unless force)
  int threads = 0;                               ///< 0: OpenMP default (OMP_NUM_THREADS or all)
  std::optional<std::filesystem::path> restart;  ///< checkpoint to start from (exists)
  bool force = false;                            ///< outputs may replace files in out_dir
  sensitivity_input wrt = sensitivity_input::alpha;  ///< squall cla: the input differentiated by
  int mode = 0;  ///< squall cla --wrt mode_frequency:N: N, the elastic mode (1-based; 0 for the other inputs)
  std::ostream* terminal = nullptr;  ///< the console when it is a terminal: the progress line draws there
};

}  // namespace squall::program
