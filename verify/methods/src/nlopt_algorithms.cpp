#include "nlopt_algorithms.hpp"

namespace arcverify::detail {

const std::vector<NloptAlgorithm>& nlopt_algorithms() {
  // name, id, gradient, inequality, equality, global, needs_local, local_needs_inequality
  static const std::vector<NloptAlgorithm> table = {
      {"GN_DIRECT", nlopt::GN_DIRECT, false, false, false, true, false, false},
      {"GN_DIRECT_L", nlopt::GN_DIRECT_L, false, false, false, true, false, false},
      {"GN_DIRECT_L_RAND", nlopt::GN_DIRECT_L_RAND, false, false, false, true, false, false},
      {"GN_DIRECT_NOSCAL", nlopt::GN_DIRECT_NOSCAL, false, false, false, true, false, false},
      {"GN_DIRECT_L_NOSCAL", nlopt::GN_DIRECT_L_NOSCAL, false, false, false, true, false, false},
      {"GN_DIRECT_L_RAND_NOSCAL", nlopt::GN_DIRECT_L_RAND_NOSCAL, false, false, false, true, false,
       false},
      {"GN_ORIG_DIRECT", nlopt::GN_ORIG_DIRECT, false, true, false, true, false, false},
      {"GN_ORIG_DIRECT_L", nlopt::GN_ORIG_DIRECT_L, false, true, false, true, false, false},
      {"GD_STOGO", nlopt::GD_STOGO, true, false, false, true, false, false},
      {"GD_STOGO_RAND", nlopt::GD_STOGO_RAND, true, false, false, true, false, false},
      {"LD_LBFGS", nlopt::LD_LBFGS, true, false, false, false, false, false},
      {"LN_PRAXIS", nlopt::LN_PRAXIS, false, false, false, false, false, false},
      {"LD_VAR1", nlopt::LD_VAR1, true, false, false, false, false, false},
      {"LD_VAR2", nlopt::LD_VAR2, true, false, false, false, false, false},
      {"LD_TNEWTON", nlopt::LD_TNEWTON, true, false, false, false, false, false},
      {"LD_TNEWTON_RESTART", nlopt::LD_TNEWTON_RESTART, true, false, false, false, false, false},
      {"LD_TNEWTON_PRECOND", nlopt::LD_TNEWTON_PRECOND, true, false, false, false, false, false},
      {"LD_TNEWTON_PRECOND_RESTART", nlopt::LD_TNEWTON_PRECOND_RESTART, true, false, false, false,
       false, false},
      {"GN_CRS2_LM", nlopt::GN_CRS2_LM, false, false, false, true, false, false},
      {"GN_MLSL", nlopt::GN_MLSL, false, false, false, true, false, false},
      {"GD_MLSL", nlopt::GD_MLSL, true, false, false, true, false, false},
      {"GN_MLSL_LDS", nlopt::GN_MLSL_LDS, false, false, false, true, false, false},
      {"GD_MLSL_LDS", nlopt::GD_MLSL_LDS, true, false, false, true, false, false},
      {"LD_MMA", nlopt::LD_MMA, true, true, false, false, false, false},
      {"LN_COBYLA", nlopt::LN_COBYLA, false, true, true, false, false, false},
      {"LN_NEWUOA", nlopt::LN_NEWUOA, false, false, false, false, false, false},
      {"LN_NEWUOA_BOUND", nlopt::LN_NEWUOA_BOUND, false, false, false, false, false, false},
      {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD, false, false, false, false, false, false},
      {"LN_SBPLX", nlopt::LN_SBPLX, false, false, false, false, false, false},
      {"LN_AUGLAG", nlopt::LN_AUGLAG, false, true, true, false, true, false},
      {"LD_AUGLAG", nlopt::LD_AUGLAG, true, true, true, false, true, false},
      {"LN_AUGLAG_EQ", nlopt::LN_AUGLAG_EQ, false, true, true, false, true, true},
      {"LD_AUGLAG_EQ", nlopt::LD_AUGLAG_EQ, true, true, true, false, true, true},
      {"LN_BOBYQA", nlopt::LN_BOBYQA, false, false, false, false, false, false},
      {"GN_ISRES", nlopt::GN_ISRES, false, true, true, true, false, false},
      {"AUGLAG", nlopt::AUGLAG, true, true, true, false, true, false},
      {"AUGLAG_EQ", nlopt::AUGLAG_EQ, true, true, true, false, true, true},
      {"G_MLSL", nlopt::G_MLSL, false, false, false, true, false, false},
      {"G_MLSL_LDS", nlopt::G_MLSL_LDS, false, false, false, true, false, false},
      {"LD_SLSQP", nlopt::LD_SLSQP, true, true, true, false, false, false},
      {"LD_CCSAQ", nlopt::LD_CCSAQ, true, true, false, false, false, false},
      {"GN_ESCH", nlopt::GN_ESCH, false, false, false, true, false, false},
      {"GN_AGS", nlopt::GN_AGS, false, true, false, true, false, false},
  };
  return table;
}

const NloptAlgorithm* find_nlopt_algorithm(const std::string& name) {
  for (const auto& a : nlopt_algorithms())
    if (name == a.name) return &a;
  return nullptr;
}

bool compiled_in(const NloptAlgorithm& a) {
  // NLopt names an algorithm its build left out "... (NOT COMPILED)" (Debian's 2.7.1: GN_AGS).
  const std::string description = nlopt::algorithm_name(a.id);
  return description.find("NOT COMPILED") == std::string::npos;
}

bool takes_this_problem(const NloptAlgorithm& a) {
  return a.inequality && compiled_in(a);
}

bool takes_vector_constraints(const NloptAlgorithm& a) {
  return a.id != nlopt::GN_AGS;
}

std::string algorithms_that_fit() {
  std::string out;
  for (const auto& a : nlopt_algorithms())
    if (takes_this_problem(a)) out += (out.empty() ? "" : ", ") + std::string(a.name);
  return out;
}

std::vector<std::string> local_algorithms(bool need_inequality) {
  std::vector<std::string> out;
  for (const auto& a : nlopt_algorithms()) {
    if (a.global || a.needs_local) continue;
    if (need_inequality && !a.inequality) continue;
    out.emplace_back(a.name);
  }
  return out;
}

}  // namespace arcverify::detail
