// run_engines (run_engines.h).
#include "engines/run_engines.h"

#include <algorithm>
#include <string>

#include "engines/evaluator_engine.h"

namespace fragcheck::engines {

std::vector<EngineRun> run_engines(const std::vector<Engine*>& engines, const EngineInput& in) {
  // What each engine says of the scene, asked once: why it does not apply (empty: it does),
  // and whether it reads captured inputs.
  std::vector<std::string> why_not(engines.size());
  std::vector<bool> reads_capture(engines.size(), false);
  std::vector<std::string> wanted;
  for (size_t k = 0; k < engines.size(); ++k) {
    if (!engines[k]->applies(in, &why_not[k])) {
      if (why_not[k].empty()) why_not[k] = "does not apply to this scene";
      continue;
    }
    why_not[k].clear();
    for (const std::string& name : engines[k]->capture_inputs(in)) {
      reads_capture[k] = true;
      if (std::find(wanted.begin(), wanted.end(), name) == wanted.end()) wanted.push_back(name);
    }
  }
  interp::FragmentCapture capture;
  std::string capture_error;
  const bool captured =
      wanted.empty() || capture_fragment_inputs(in.scene, in.prepared, in.threads, wanted, &capture, &capture_error);
  EngineInput with_capture = in;
  if (captured && !wanted.empty()) with_capture.capture = &capture;

  std::vector<EngineRun> runs;
  for (size_t k = 0; k < engines.size(); ++k) {
    EngineRun r;
    if (!why_not[k].empty()) {
      r.name = engines[k]->name();
      r.error = why_not[k];
    } else if (reads_capture[k] && !captured) {
      r.name = engines[k]->name();
      r.error = "the interpreter produced no inputs for the oracle: " + capture_error;
    } else {
      r = engines[k]->run(with_capture);
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace fragcheck::engines
