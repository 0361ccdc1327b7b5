// run_engines (run_engines.h).
#include "engines/run_engines.h"

#include <algorithm>
#include <string>

#include "engines/evaluator_engine.h"

namespace fragcheck::engines {

std::vector<EngineRun> run_engines(const std::vector<Engine*>& engines, const EngineInput& in) {
  std::vector<std::string> wanted;
  for (const Engine* e : engines) {
    std::string why;
    if (!e->applies(in, &why)) continue;
    for (const std::string& name : e->capture_inputs(in))
      if (std::find(wanted.begin(), wanted.end(), name) == wanted.end()) wanted.push_back(name);
  }
  interp::FragmentCapture capture;
  std::string capture_error;
  bool captured = wanted.empty() ||
                  capture_fragment_inputs(in.scene, in.prepared, in.threads, wanted, &capture, &capture_error);
  EngineInput with_capture = in;
  with_capture.capture = captured && !wanted.empty() ? &capture : in.capture;

  std::vector<EngineRun> runs;
  for (Engine* e : engines) {
    std::string why;
    EngineRun r;
    if (!e->applies(with_capture, &why)) {
      r.name = e->name();
      r.error = why;
    } else if (!captured && !e->capture_inputs(with_capture).empty()) {
      r.name = e->name();
      r.error = "the interpreter produced no inputs for the oracle: " + capture_error;
    } else {
      r = e->run(with_capture);
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace fragcheck::engines
