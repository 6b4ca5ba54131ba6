// drlab constants --theta-star D --kappa D [--degree d] [--gamma g] [--alpha a] [--out FILE]: every
// constant the thesis derives (verify/hypotheses/constants.h), each with its section, formula, whether
// its hypotheses hold for these parameters and, when not, why — JSON drlab.constants/1 in the
// envelope of engine/core/envelope.h (docs/constants.md lists the constants).
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/atomic_file.h"
#include "engine/core/envelope.h"
#include "verify/hypotheses/constants.h"

namespace drlab::cli {

void add_constants_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand(
      "constants", "Print the thesis's constants (rho, beta, C1, C2, eta, mu, C, sigma, output angles, zeta, ...) "
                   "for an input angle bound and an angle parameter, as JSON (schema drlab.constants/1)");
  auto theta = std::make_shared<double>(60);
  auto kappa = std::make_shared<double>(0);
  auto degree = std::make_shared<std::uint64_t>(0);
  auto gamma = std::make_shared<double>(0);
  auto out = std::make_shared<std::string>();
  sub->add_option("--theta-star", *theta,
                  "The input's smallest angle theta* in degrees (values above 60 are read as 60, as the thesis "
                  "does; section 7.4's non-acute condition uses the value given)")
      ->required()
      ->check(real_in(0, 180));
  sub->add_option("--kappa", *kappa,
                  "The angle parameter in degrees: kappa for Chapters II-III and section 7.4, kappa-hat for "
                  "Chapters V-VI")
      ->required()
      ->check(real_in(0, kMaxMinAngleDeg));
  CLI::Option* degree_option =
      sub->add_option("--degree", *degree,
                      "Section 3.2's d, the largest input degree (default min{7, floor(2 pi/theta*)}, the "
                      "worst case Assumption 3.2.1 allows)")
          ->transform(count_in(64));
  CLI::Option* gamma_option =
      sub->add_option("--gamma", *gamma,
                      "Chapter IV's augmenter constant for every gamma-dependent constant (default: 5 for the "
                      "Bounded Reduction Augmenters of Algorithms 1-2, (5 + sqrt 13)/2 for the Feature Size "
                      "Augmenters of Algorithms 3-4: Claim 4.2.3's (3 + sqrt 13)/2 is false, and is reported as "
                      "gamma_claim_4_2_3)")
          ->check(real_in(0, 1e6));
  auto alpha = std::make_shared<double>(0);
  CLI::Option* alpha_option =
      sub->add_option("--alpha", *alpha,
                      "Chapter VII's alpha in degrees, for the whirl constants (h_alpha, the bounds (18), (19), "
                      "Figure 33's function); default the minimum output angle of section 5.8 at --theta-star and "
                      "--kappa, which is at most 30")
          ->check(real_in(0, 60));
  CLI::Option* out_option = sub->add_option("--out", *out, "Write the JSON to this file instead of stdout");
  sub->footer("Exit status: 0 printed (or written); 2 an option out of its range or an unusable --out.");
  run = [theta, kappa, degree, gamma, alpha, out, degree_option, gamma_option, alpha_option, out_option]() {
    const bool write = out_option->count() > 0;
    if (write) check_output_file(*out);  // an unusable --out is exit 2 before any work
    verify::constants::Params p;
    p.theta_star_deg = *theta;
    p.kappa_deg = *kappa;
    if (degree_option->count() > 0) p.degree = static_cast<int>(*degree);
    if (gamma_option->count() > 0) p.gamma = *gamma;
    if (alpha_option->count() > 0) p.alpha_deg = *alpha;
    auto j = envelope<nlohmann::ordered_json>("drlab.constants/1");
    nlohmann::ordered_json params;
    params["theta_star_deg"] = p.theta_star_deg;
    params["theta_star_used_deg"] = p.theta_star_deg < 60 ? p.theta_star_deg : 60.0;
    params["kappa_deg"] = p.kappa_deg;
    if (p.degree) params["degree"] = *p.degree;
    if (p.gamma) params["gamma"] = *p.gamma;
    if (p.alpha_deg) params["alpha_deg"] = *p.alpha_deg;
    j["parameters"] = params;
    j["constants"] = verify::constants::to_json(verify::constants::all_constants(p));
    const std::string text = j.dump(2) + "\n";
    if (write) {
      write_file_atomically(*out, text);
    } else {
      std::cout << text;
    }
    return kExitOk;
  };
}

}  // namespace drlab::cli
