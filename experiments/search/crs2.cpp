// CRS2 with local mutation (Kaelo and Ali 2006; NLopt GN_CRS2_LM): a global method, a population of
// random points in the box whose worst is replaced by reflections through the centroid of a
// random simplex. Its population is NLopt's default, 10 (n + 1).
#include "experiments/search/nlopt_method.h"

namespace drlab::search {

namespace {
class Method final : public NloptMethod {
 public:
  Method() : NloptMethod("crs2", nlopt::GN_CRS2_LM, true) {}

};
}  // namespace

std::unique_ptr<Optimizer> make_crs2() { return std::make_unique<Method>(); }

}  // namespace drlab::search
