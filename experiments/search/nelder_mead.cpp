// Nelder-Mead's simplex (1965; NLopt LN_NELDERMEAD, with bounds by projection): a local method.
// The initial simplex spans a tenth of the box in each coordinate.
#include "experiments/search/nlopt_method.h"

namespace drlab::search {

namespace {
class Method final : public NloptMethod {
 public:
  Method() : NloptMethod("nelder-mead", nlopt::LN_NELDERMEAD, false) {}
  void configure(nlopt::opt& opt, const Box& box) const override {
    std::vector<double> step(box.dimension());
    for (std::size_t i = 0; i < box.dimension(); ++i) step[i] = (box.upper[i] - box.lower[i]) / 10;
    opt.set_initial_step(step);
  }
};
}  // namespace

std::unique_ptr<Optimizer> make_nelder_mead() { return std::make_unique<Method>(); }

}  // namespace drlab::search
