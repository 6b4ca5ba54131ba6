#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "verify/events/support.h"
#include "verify/hypotheses/constants.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify::per_event {

CheckResult lemma_5_7_1(const EventCheckInput& in, Check& check) { return augmented_midpoint_lemma(in, check, true); }

}  // namespace drlab::verify::per_event
