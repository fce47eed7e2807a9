// A small typed reader over yaml-cpp nodes for the configuration parsers.
//
// A YamlReader is one node plus where it sits: the file label and the dotted key path
// (`scene.fibers[1].elements`). Every way a value can be wrong -- missing, wrong type,
// out of range, an unknown or duplicate key -- becomes a ConfigError naming the file,
// the line and column (yaml-cpp's mark of the node; for a missing key, of the map that
// lacks it), that path, the value as written and the rule, so the parsers above it only
// state rules. Scalars are converted by yaml-cpp (YAML::convert<T>) after the checks that
// make the rules stricter than its conversions (no quoted numbers, no octal, no `y`/`n`). Reading
// never modifies the tree (yaml-cpp's non-const operator[] would insert keys, so all look-ups here
// go through const nodes).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/vec.h"

namespace fiberdem {

/// A range of allowed real values with its wording in error messages.
struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = false;
  bool hi_inclusive = false;

  static Interval above(double lo) { return {lo, kInf, false, false}; }    ///< > lo
  static Interval at_least(double lo) { return {lo, kInf, true, false}; }  ///< >= lo
  static Interval open(double lo, double hi) { return {lo, hi, false, false}; }
  static Interval open_closed(double lo, double hi) { return {lo, hi, false, true}; }
  static Interval closed(double lo, double hi) { return {lo, hi, true, true}; }

  bool contains(double x) const;
  /// "must be > 0", "must be >= 1", "must be in (-1, 0.5)".
  std::string rule() const;

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// Shortest text that reads back as the same double (used in rules and messages).
std::string format_number(double x);

/// The rule for an unknown key: "unknown key; did you mean 'poisson_ratio'?" when one of
/// the allowed keys is close (edit distance), else "unknown key; allowed keys: a, b, c".
std::string unknown_key_rule(const std::string& key, const std::vector<std::string>& allowed);

/// The allowed word closest to `word` by edit distance, or "" if none is plausibly meant.
std::string closest_word(const std::string& word, const std::vector<std::string>& options);

/// The node as the user wrote it: scalar text (quoted if it was quoted), or flow YAML.
std::string written(const YAML::Node& node);

/// Reads a whole text file; a file that cannot be opened is a ConfigError(path, "", "", why).
std::string read_text_file(const std::string& path);

/// The text with every line break as LF. YAML reads CR LF and a lone CR as line breaks
/// (YAML 1.2, section 5.4), yaml-cpp 0.7 only LF and CR LF: without this a lone CR would be
/// part of a scalar (`0.1\r` read as 0.1, emitted as written, and read back as another
/// scalar once the emitter's LF follows it). Every text goes through it before yaml-cpp.
std::string normalize_line_breaks(const std::string& text);

/// Parses one YAML document; invalid YAML or several documents are a ConfigError
/// (key "", yaml-cpp's line and column in the rule).
YAML::Node load_yaml_document(const std::string& text, const std::string& file_label);

/// A copy of the node built by the program, not parsed: it carries no position (a value
/// given by --set is not in the file, and its position in the --set text is not one there).
YAML::Node without_position(const YAML::Node& node);

class YamlReader {
 public:
  /// `where` is the position reported when the node is absent (the map that lacks it).
  YamlReader(YAML::Node node, std::string path, std::string file,
             YAML::Mark where = YAML::Mark::null_mark());

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }
  /// False for a key that is absent from its map.
  bool present() const { return node_.IsDefined(); }

  [[noreturn]] void fail(const std::string& rule) const;
  /// Line and column of the node in its file, counted from 1; 0 when it has none.
  int line() const { return mark_.is_null() ? 0 : mark_.line + 1; }
  int column() const { return mark_.is_null() ? 0 : mark_.column + 1; }

  // --- maps (a null node, e.g. `material:` with nothing under it, reads as an empty map)
  void expect_map() const;
  /// Rejects duplicate keys, non-scalar keys and keys not in `allowed`. A key in
  /// `foreign` gets `foreign_rule` instead of the did-you-mean (keys of the other
  /// experiment kind).
  void check_keys(const std::vector<std::string>& allowed,
                  const std::vector<std::string>& foreign = {},
                  const std::string& foreign_rule = {}) const;
  bool has(const std::string& key) const;
  YamlReader child(const std::string& key) const;
  /// The child, or a ConfigError "required key missing" naming it.
  YamlReader require(const std::string& key) const;
  /// Keys of the map in file order.
  std::vector<std::string> keys() const;

  // --- sequences (null reads as empty)
  std::size_t sequence_size() const;
  YamlReader element(std::size_t index) const;

  // --- scalars
  /// True for the plain (unquoted or quoted) scalar `word`, e.g. `auto`.
  bool is_word(const std::string& word) const;
  double number() const;  ///< a finite real number
  double number(const Interval& range) const;
  long long integer(long long min, long long max = std::numeric_limits<long long>::max()) const;
  bool boolean() const;
  std::string text() const;  ///< any scalar except null, as a string
  /// One of `options`; otherwise an error listing them (with a did-you-mean).
  std::string choice(const std::vector<std::string>& options) const;
  Vec3 vec3() const;
  /// `auto` (returned as 0) or an integer >= 1: element counts.
  int count_or_auto() const;
  /// `auto` (returned empty) or a number in `range`.
  std::optional<double> number_or_auto(const Interval& range) const;

  // --- optional keys of this map: set `out` only when the key is present
  void read(const std::string& key, double& out, const Interval& range) const;
  void read(const std::string& key, int& out, long long min, long long max) const;
  void read(const std::string& key, bool& out) const;
  void read(const std::string& key, std::string& out) const;
  void read(const std::string& key, Vec3& out) const;

 private:
  void expect_scalar(const char* what) const;

  YAML::Node node_;
  std::string path_;
  std::string file_;
  YAML::Mark mark_;
};

}  // namespace fiberdem
