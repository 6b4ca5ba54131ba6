#include "verify/theorems/output_checks.h"

#include "verify/theorems/theorems_counts.h"

#include "verify/mesh/angle_bound.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>

#include "verify/lfs/outward.h"
#include "verify/lfs/rtree.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/theorems_ch7.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify {

CheckResult theorem_4_2_2(const TheoremInput& in, Check& check) {
  return augment_theorem_check(AugmentTheorem::FeatureSize, check, in.input, in.options.augmented, in.lfs, in.options);
}

}  // namespace drlab::verify
