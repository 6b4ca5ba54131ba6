// BOBYQA (Powell 2009; NLopt LN_BOBYQA): a local method on quadratic models through 2n + 1 points,
// bound-constrained. The initial trust radius is a tenth of the box's narrowest side: the
// objectives here are not smooth at the scale of a rounding, and a model built on nearby points
// only would see noise.
#include <algorithm>

#include "experiments/search/nlopt_method.h"

namespace drlab::search {

namespace {
class Method final : public NloptMethod {
 public:
  Method() : NloptMethod("bobyqa", nlopt::LN_BOBYQA, false) {}
  void configure(nlopt::opt& opt, const Box& box) const override {
    std::vector<double> step(box.dimension());
    double narrow = box.upper[0] - box.lower[0];
    for (std::size_t i = 0; i < box.dimension(); ++i) narrow = std::min(narrow, box.upper[i] - box.lower[i]);
    for (double& s : step) s = narrow / 10;
    opt.set_initial_step(step);
  }
};
}  // namespace

std::unique_ptr<Optimizer> make_bobyqa() { return std::make_unique<Method>(); }

}  // namespace drlab::search
