// libFuzzer target: the bytes as a case's case.yaml, read by CaseConfig::load_file (the
// schema of doc/adding-a-case.md: points or a sweep, variants, settings, tolerances, studies),
// then asked what the harness asks of every case before preparing it: its points, studies,
// tolerances per variant; then, as the shared impact shape (cases/impact/, which reads no file),
// audit_case: every point of every variant prepared (its scene built and checked, not run) and
// every key read. Expected refusals are InputError and yaml-cpp's exceptions; anything else is a
// crash. The case shapes that read scene or table files named in the YAML are not prepared, so
// no input reads a file elsewhere on the machine.
#include "fuzz_common.hpp"

#include "cases/impact/impact_case.hpp"
#include "harness/case_config.hpp"

#include <yaml-cpp/exceptions.h>

namespace {

// Fuzz-only bound: preparing a point builds and checks its scene, so a case of up to 10,000
// points (kMaxCasePoints) could take seconds; a few dozen cover every branch of prepare.
constexpr std::size_t kFuzzMaxPreparedPoints = 64;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      vdem::fuzz::write_input("case.yaml",
                              std::string_view(reinterpret_cast<const char*>(data), size))
          .string();
  try {
    const auto c = vdem::verification::CaseConfig::load_file(vdem::fuzz::work_dir().string(), path);
    (void)c.studies();
    (void)c.describe_tolerances();
    for (const std::string& v : c.variants())
      (void)c.describe_tolerances(v);
    if (c.points().size() <= kFuzzMaxPreparedPoints)
      vdem::verification::audit_case(*vdem::verification::make_case_shape_impact(c));
  } catch (const vdem::InputError&) {
  } catch (const YAML::Exception&) {
  }
  return 0;
}
