#include "engine/engines/engine.h"


#include "engine/engines/registry.h"
#include "engine/kernel/predicates.h"

namespace drlab::engines {

EngineRun run_engine(const Pslg& input, const EngineOptions& options) {
  if (options.domain.changes_input()) {
    const MeshedPslg meshed = meshed_pslg(input, options.domain);
    EngineOptions rest = options;
    rest.domain = DomainSpec{};
    EngineRun run = run_engine(meshed.pslg, rest);
    run.report["domain"] = meshed.report;
    return run;
  }
  const EngineRow* row = &engine_row(options.engine);
#ifdef DRLAB_COUNT_PREDICATES
  const kernel::PredicateCounters before = kernel::predicate_counters();
#endif
  EngineRun run = row->run(input, options);
#ifdef DRLAB_COUNT_PREDICATES
  const kernel::PredicateCounters& after = kernel::predicate_counters();
  run.report["predicates"] = {{"orient", after.orient - before.orient},
                              {"orient_exact", after.orient_exact - before.orient_exact},
                              {"incircle", after.incircle - before.incircle},
                              {"incircle_exact", after.incircle_exact - before.incircle_exact},
                              {"diametral", after.diametral - before.diametral},
                              {"diametral_exact", after.diametral_exact - before.diametral_exact}};
#endif
  return run;
}

}  // namespace drlab::engines
