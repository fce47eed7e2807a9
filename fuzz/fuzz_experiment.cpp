// libFuzzer target for the experiment-file parser and validator (io/config_parser.h). The
// input is the YAML text of an experiment file, optionally followed by a NUL byte and
// --set overrides, one per line. Bad input must end in a ConfigError (what `fiberdem`
// reports with exit status 2); a valid input's recorded YAML must read back as the same
// experiment (the same struct, the same YAML text). Anything else is a finding: an exception
// escaping (another type, or a ConfigError from the recorded YAML; std::terminate), a crash,
// a leak, undefined behaviour (the target is built with ASan and UBSan), a round trip that
// differs (abort).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/config_parser.h"

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    if (end > begin) out.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string text = input.substr(0, nul);
  const std::vector<std::string> overrides =
      nul == std::string::npos ? std::vector<std::string>{} : lines(input.substr(nul + 1));
  fiberdem::ExperimentConfig config;
  try {
    config = fiberdem::parse_experiment(text, "fuzz.yaml", overrides);
  } catch (const fiberdem::ConfigError&) {
    return 0;  // bad input, reported as such
  }
  // The recorded YAML of a valid experiment is valid: a ConfigError here is not caught.
  const fiberdem::ExperimentConfig again = fiberdem::parse_experiment(config.yaml, "fuzz.yaml");
  if (!(again == config)) std::abort();
  return 0;
}
