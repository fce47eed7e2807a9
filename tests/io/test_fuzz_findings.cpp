// Inputs the fuzzer (fuzz/fuzz_experiment.cpp) failed on stay fixed: each file of
// fuzz/findings/ is either bad input (a ConfigError) or a valid experiment whose recorded
// YAML reads back as the same experiment, the property the fuzz target checks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/config_parser.h"
#include "io/yaml_reader.h"

using namespace fiberdem;
namespace fs = std::filesystem;

namespace {

// A fuzz input: the YAML text, then optionally a NUL byte and one --set override a line.
struct FuzzInput {
  std::string text;
  std::vector<std::string> overrides;
};

FuzzInput split_fuzz_input(const std::string& input) {
  const std::size_t nul = input.find('\0');
  FuzzInput result{input.substr(0, nul), {}};
  if (nul == std::string::npos) return result;
  std::istringstream rest(input.substr(nul + 1));
  for (std::string line; std::getline(rest, line);)
    if (!line.empty()) result.overrides.push_back(line);
  return result;
}

}  // namespace

TEST_CASE("every input the fuzzer failed on is bad input or round-trips", "[io][config][fuzz]") {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(FIBERDEM_SOURCE_DIR "/fuzz/findings"))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  CHECK_FALSE(files.empty());
  for (const fs::path& file : files) {
    INFO("finding: " << file.filename().string());
    const FuzzInput input = split_fuzz_input(read_text_file(file.string()));
    ExperimentConfig config;
    try {
      config = parse_experiment(input.text, "fuzz.yaml", input.overrides);
    } catch (const ConfigError& e) {
      SUCCEED("bad input: " << e.what());
      continue;
    }
    INFO("YAML that ran:\n" << config.yaml);
    const ExperimentConfig again = parse_experiment(config.yaml, "fuzz.yaml");
    CHECK(again == config);
  }
}

TEST_CASE("a lone CR is a line break, as in YAML, not part of a value", "[io][config][fuzz]") {
  // fuzz/findings/roundtrip-e82ab039.yaml in small: yaml-cpp alone reads `0.1\r\r` as the
  // scalar "0.1\r\r" (its number conversion then skips the CRs), emits it as written, and
  // reads the emitted CR before its LF as one CR LF break: each pass lost a CR.
  const std::string text =
      "experiment: triaxial\rfibers: {diameter: 2.4e-3, aspect_ratio: 25, count: 10}\r\n"
      "triaxial: {confining_pressure: 1.0e4}\r"
      "material:\r  bond_damping: 0.1    \r\r        # comment\r  density: 1000\r";
  const ExperimentConfig config = parse_experiment(text, "cr.yaml");
  CHECK(config.material.bond_damping == 0.1);
  CHECK(config.material.density == 1000.0);
  CHECK(config.yaml.find('\r') == std::string::npos);
  const ExperimentConfig again = parse_experiment(config.yaml, "cr.yaml");
  CHECK(again == config);
  // A --set value is YAML text too.
  const ExperimentConfig set = parse_experiment(text, "cr.yaml", {"material.bond_damping=0.2\r"});
  CHECK(set.material.bond_damping == 0.2);
  CHECK(parse_experiment(set.yaml, "cr.yaml") == set);
}

TEST_CASE("line breaks are normalised to LF, CR LF and lone CR alike", "[io][config][fuzz]") {
  CHECK(normalize_line_breaks("a\r\nb\rc\nd\r") == "a\nb\nc\nd\n");
  CHECK(normalize_line_breaks("\r\r\n\n") == "\n\n\n");
  CHECK(normalize_line_breaks("") == "");
}
