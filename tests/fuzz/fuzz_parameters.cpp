// libFuzzer target: parameter-set files (ParameterSet::loadFile on the Engine's
// full set, as `grasp-cli ... --params FILE` loads them). All-or-nothing: a
// refused file must leave every value as it was.
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "pipeline/engine.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gw::ParameterSet defaults = gw::Engine().parameters();
  const std::string path = gw::fuzz::writeInput(data, size, ".json", "gw_fuzz_params");
  gw::ParameterSet set = defaults;
  try {
    set.loadFile(path);
  } catch (const gw::Error&) {
    // Value by value (cheaper than comparing toJson() of both sets, which took 40 % of
    // the time per input).
    bool changed = false;
    for (const gw::ParamSpec& spec : defaults.specs())
      changed = changed || !(set.value(spec.name) == defaults.value(spec.name));
    if (changed) {
      std::fprintf(stderr, "finding: a refused parameter file changed values\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finding: exception that is not a gw::Error escaped: %s\n", e.what());
    std::abort();
  }
  return 0;
}
