// ISRES, Improved Stochastic Ranking Evolution Strategy (Runarsson and Yao 2005; NLopt GN_ISRES): a
// global evolution strategy, population 20 (n + 1) by NLopt's default.
#include "experiments/search/nlopt_method.h"

namespace drlab::search {

namespace {
class Method final : public NloptMethod {
 public:
  Method() : NloptMethod("isres", nlopt::GN_ISRES, true) {}

};
}  // namespace

std::unique_ptr<Optimizer> make_isres() { return std::make_unique<Method>(); }

}  // namespace drlab::search
