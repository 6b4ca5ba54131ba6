// The one adapter from Optimizer to an NLopt algorithm: each method file (crs2.cpp, bobyqa.cpp,
// ...) is a row made of this with its nlopt::algorithm and its own settings.
#pragma once

#include <nlopt.hpp>

#include "experiments/search/optimizer.h"

namespace drlab::search {

class NloptMethod : public Optimizer {
 public:
  NloptMethod(std::string_view name, nlopt::algorithm algorithm, bool global)
      : name_(name), algorithm_(algorithm), global_(global) {}
  std::string_view name() const override { return name_; }
  bool global() const override { return global_; }
  RunResult minimise(const ObjectiveFunction& f, const Box& box, const std::vector<double>& start, const Budget& budget,
                     std::uint64_t seed) const override;

 protected:
  // A method's own settings (a population size, an initial step) before the run starts.
  virtual void configure(nlopt::opt& /*opt*/, const Box& /*box*/) const {}

 private:
  std::string_view name_;
  nlopt::algorithm algorithm_;
  bool global_;
};

}  // namespace drlab::search
