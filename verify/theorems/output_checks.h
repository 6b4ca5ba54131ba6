// Every output theorem check (verify/registry.cpp lists them), one file each in this folder,
// named by its thesis number.
#pragma once

#include "verify/theorems/theorems.h"
#include "verify/theorems/theorems_ch7.h"
#include "verify/theorems/theorems_counts.h"

namespace drlab::verify {

// Each receives its registry row's Check once the row's hypotheses hold (run_check).
CheckResult lemma_2_5_6(const TheoremInput& in, Check& check);
CheckResult lemma_5_5_3(const TheoremInput& in, Check& check);
CheckResult corollary_5_5_4(const TheoremInput& in, Check& check);
CheckResult corollary_5_6_1_angles(const TheoremInput& in, Check& check);
CheckResult corollary_2_5_7(const TheoremInput& in, Check& check);
CheckResult corollary_5_6_1_counts(const TheoremInput& in, Check& check);
CheckResult mitchell_11(const TheoremInput& in, Check& check);
CheckResult corollary_5_7_3_optimality(const TheoremInput& in, Check& check);
CheckResult section_7_4_optimality(const TheoremInput& in, Check& check);
CheckResult lemma_7_0_5(const TheoremInput& in, Check& check);
CheckResult theorem_7_2_2(const TheoremInput& in, Check& check);
CheckResult theorem_7_3_2(const TheoremInput& in, Check& check);
CheckResult theorem_4_1_2(const TheoremInput& in, Check& check);
CheckResult theorem_4_2_2(const TheoremInput& in, Check& check);

}  // namespace drlab::verify
