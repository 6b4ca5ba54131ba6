// ESCH (da Silva Santos et al. 2010; NLopt GN_ESCH): a global evolutionary algorithm.
#include "experiments/search/nlopt_method.h"

namespace drlab::search {

namespace {
class Method final : public NloptMethod {
 public:
  Method() : NloptMethod("esch", nlopt::GN_ESCH, true) {}

};
}  // namespace

std::unique_ptr<Optimizer> make_esch() { return std::make_unique<Method>(); }

}  // namespace drlab::search
