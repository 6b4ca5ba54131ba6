// Sbplx (Rowan's Subplex, 1990, reimplemented in NLopt as LN_SBPLX): Nelder-Mead on subspaces, a
// local method robust to noisy and discontinuous objectives. Initial step a tenth of the box.
#include "experiments/search/nlopt_method.h"

namespace drlab::search {

namespace {
class Method final : public NloptMethod {
 public:
  Method() : NloptMethod("sbplx", nlopt::LN_SBPLX, false) {}
  void configure(nlopt::opt& opt, const Box& box) const override {
    std::vector<double> step(box.dimension());
    for (std::size_t i = 0; i < box.dimension(); ++i) step[i] = (box.upper[i] - box.lower[i]) / 10;
    opt.set_initial_step(step);
  }
};
}  // namespace

std::unique_ptr<Optimizer> make_sbplx() { return std::make_unique<Method>(); }

}  // namespace drlab::search
