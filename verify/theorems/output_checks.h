// Every output theorem check (verify/registry.cpp lists them), one file each in this folder,
// named by its thesis number.
#pragma once

#include "verify/theorems/theorems.h"
#include "verify/theorems/theorems_ch7.h"
#include "verify/theorems/theorems_counts.h"

namespace drlab::verify {

CheckResult lemma_2_5_6(const TheoremInput& in, Check& check);
CheckResult lemma_5_5_3(const TheoremInput& in, Check& check);
CheckResult theorem_4_1_2(const TheoremInput& in, Check& check);
CheckResult theorem_4_2_2(const TheoremInput& in, Check& check);

}  // namespace drlab::verify
