#include "engine/engines/engine.h"

#include <stdexcept>

#include "engine/engines/registry.h"
#include "engine/kernel/hull.h"

namespace drlab::engines {

EngineRun run_engine(const Pslg& input, const EngineOptions& options) {
  if (options.convex_hull) {
    kernel::HullClosure closed = kernel::close_convex_hull(input);
    EngineOptions rest = options;
    rest.convex_hull = false;
    EngineRun run = run_engine(closed.pslg, rest);
    run.report["convex_hull"] = {{"segments_added", closed.added}, {"marker", 1}};
    return run;
  }
  const EngineRow* row = find_engine(options.engine);
  if (row == nullptr) {
    throw std::invalid_argument("unknown engine '" + options.engine + "' (known: " + engine_names() + ")");
  }
  return row->run(input, options);
}

}  // namespace drlab::engines
