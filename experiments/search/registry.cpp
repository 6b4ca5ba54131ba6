// The methods a search configuration may name: one row per file of this directory. Another
// method is its file and its row here (a static library drops self-registering objects, so the
// table is written out).
#include "experiments/search/optimizer.h"

namespace drlab::search {

std::unique_ptr<Optimizer> make_crs2();
std::unique_ptr<Optimizer> make_isres();
std::unique_ptr<Optimizer> make_esch();
std::unique_ptr<Optimizer> make_bobyqa();
std::unique_ptr<Optimizer> make_nelder_mead();
std::unique_ptr<Optimizer> make_sbplx();

const std::vector<OptimizerRow>& optimizers() {
  static const std::vector<OptimizerRow> rows = {
      {"crs2", true, "CRS2 with local mutation (NLopt GN_CRS2_LM)", make_crs2},
      {"isres", true, "ISRES evolution strategy (NLopt GN_ISRES)", make_isres},
      {"esch", true, "ESCH evolutionary algorithm (NLopt GN_ESCH)", make_esch},
      {"bobyqa", false, "BOBYQA, quadratic models (NLopt LN_BOBYQA)", make_bobyqa},
      {"nelder-mead", false, "Nelder-Mead simplex (NLopt LN_NELDERMEAD)", make_nelder_mead},
      {"sbplx", false, "Subplex (NLopt LN_SBPLX)", make_sbplx},
  };
  return rows;
}

std::unique_ptr<Optimizer> make_optimizer(std::string_view name) {
  for (const OptimizerRow& r : optimizers()) {
    if (r.name == name) return r.make();
  }
  return nullptr;
}

}  // namespace drlab::search
