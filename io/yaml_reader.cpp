#include "io/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/config_error.h"

namespace fiberdem {

namespace {

// A written value longer than this is cut in messages: a 500-node polyline would
// otherwise bury the rule.
constexpr std::size_t kMaxWrittenLength = 80;

bool is_quoted(const YAML::Node& node) {
  // yaml-cpp tags plain scalars "?" and quoted ones "!" (the non-specific tags of the spec).
  return node.Tag() == "!";
}

// A plain (unquoted) scalar that yaml-cpp reads as a double. yaml-cpp's conversion skips
// trailing white space (`0.1\f` reads as 0.1); in YAML that scalar is a string, and the
// emitter quotes it, so it would not read back as a number: no white space is a number.
bool decode_number(const YAML::Node& node, double& out) {
  if (!node.IsScalar() || is_quoted(node)) return false;
  const std::string& s = node.Scalar();
  if (std::any_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; }))
    return false;
  return YAML::convert<double>::decode(node, out);
}

// Decimal digits with an optional sign and no leading zero. yaml-cpp's integer conversion
// reads its text with the stream's base detection, so `010` would be 8 and `0x10` 16, where
// YAML's core schema reads 10 and a string; only this form is given to it.
bool is_decimal_integer(const std::string& s) {
  const std::size_t digits = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (digits == s.size()) return false;
  if (s[digits] == '0' && s.size() > digits + 1) return false;
  return std::all_of(s.begin() + static_cast<std::ptrdiff_t>(digits), s.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

// Digits with an optional sign and a leading zero: `007`, `-01`.
bool has_leading_zero(const std::string& s) {
  const std::size_t digits = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
  return s.size() > digits + 1 && s[digits] == '0' &&
         std::all_of(s.begin() + static_cast<std::ptrdiff_t>(digits), s.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

bool is_boolean_word(const std::string& s) {
  static const std::set<std::string> words = {"true", "false", "True", "False", "TRUE", "FALSE",
                                              "yes",  "no",    "Yes",  "No",    "YES",  "NO",
                                              "on",   "off",   "On",   "Off",   "ON",   "OFF"};
  return words.count(s) > 0;
}

// What the node is, for "must be a number, not a sequence".
std::string kind_of(const YAML::Node& node) {
  if (!node.IsDefined()) return "missing";
  if (node.IsNull()) return "null";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  if (is_quoted(node)) return "a quoted string";
  double x;
  if (decode_number(node, x)) return "a number";
  if (is_boolean_word(node.Scalar())) return "a boolean";
  return "a string";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Levenshtein distance, one row at a time.
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Where each document of a YAML stream starts, without building its nodes.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

std::string yaml_error(const YAML::Mark& mark, const std::string& what) {
  // yaml-cpp counts lines and columns from 0; editors count from 1.
  return "not valid YAML at line " + std::to_string(mark.line + 1) + ", column " +
         std::to_string(mark.column + 1) + ": " + what;
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words)
    s += (s.empty() ? "" : ", ") + w;
  return s;
}

}  // namespace

bool Interval::contains(double x) const {
  const bool above_lo = lo_inclusive ? x >= lo : x > lo;
  const bool below_hi = hi_inclusive ? x <= hi : x < hi;
  return above_lo && below_hi;
}

std::string Interval::rule() const {
  if (std::isinf(hi))
    return std::string("must be ") + (lo_inclusive ? ">= " : "> ") + format_number(lo);
  if (std::isinf(lo))
    return std::string("must be ") + (hi_inclusive ? "<= " : "< ") + format_number(hi);
  return std::string("must be in ") + (lo_inclusive ? "[" : "(") + format_number(lo) + ", " +
         format_number(hi) + (hi_inclusive ? "]" : ")");
}

std::string format_number(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string closest_word(const std::string& word, const std::vector<std::string>& options) {
  const std::string w = lower(word);
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const auto& option : options) {
    const std::string o = lower(option);
    std::size_t d = edit_distance(w, o);
    // Part of a longer key ("elements" for "elements_per_fiber", "step" for "time_step")
    // is a likely slip too.
    if (w.size() >= 4 && (o.find(w) != std::string::npos || w.find(o) != std::string::npos))
      d = std::min<std::size_t>(d, 1);
    if (d < best_distance) best_distance = d, best = option;
  }
  // Allow about one typo per four letters: close enough to be meant, far enough that a
  // short unrelated key is not "corrected" into another.
  const std::size_t limit = w.size() <= 4 ? 1 : (w.size() <= 8 ? 2 : 3);
  return best_distance <= limit ? best : std::string();
}

std::string unknown_key_rule(const std::string& key, const std::vector<std::string>& allowed) {
  const std::string suggestion = closest_word(key, allowed);
  if (!suggestion.empty()) return "unknown key; did you mean '" + suggestion + "'?";
  return "unknown key; allowed keys here: " + join(allowed);
}

std::string written(const YAML::Node& node) {
  if (!node.IsDefined()) return "";
  if (node.IsNull()) return "null";
  std::string text;
  if (node.IsScalar()) {
    text = is_quoted(node) ? "\"" + node.Scalar() + "\"" : node.Scalar();
  } else {
    YAML::Emitter out;
    out.SetSeqFormat(YAML::Flow);
    out.SetMapFormat(YAML::Flow);
    out << node;
    text = out.c_str();
  }
  if (text.size() > kMaxWrittenLength) text = text.substr(0, kMaxWrittenLength - 3) + "...";
  return text;
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path, "", "", "cannot read: is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(path, "", "", std::string("cannot open file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path, "", "", "cannot read file");
  return text.str();
}

std::string normalize_line_breaks(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
    } else if (i + 1 == text.size() || text[i + 1] != '\n') {
      out += '\n';
    }
  }
  return out;
}

YAML::Node load_yaml_document(const std::string& raw_text, const std::string& file_label) {
  const std::string text = normalize_line_breaks(raw_text);
  // The documents are counted by their starts, not with YAML::LoadAll: on a token where no
  // node can start (a lone `,`), yaml-cpp 0.7's parser reports an empty document again and
  // again without consuming it, and LoadAll loops forever, allocating (yaml-cpp issue 1040;
  // found by fuzz/fuzz_experiment.cpp). Every real document consumes input, so a document
  // that starts where the one before it did is that loop.
  DocumentStarts documents;
  YAML::Node root;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(documents)) {
      const auto& s = documents.starts;
      if (s.size() >= 2 && s[s.size() - 1].pos == s[s.size() - 2].pos)
        throw ConfigError(file_label, "", "", yaml_error(s.back(), "no value can start here"));
    }
    if (documents.starts.size() == 1) root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file_label, "", "", yaml_error(e.mark, e.msg));
  }
  if (documents.starts.size() > 1)
    throw ConfigError(file_label, "", "",
                      "holds " + std::to_string(documents.starts.size()) +
                          " YAML documents (separated by ---); a configuration file holds one");
  return root;
}

YAML::Node without_position(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: {
      YAML::Node copy(node.Scalar());
      copy.SetTag(node.Tag());  // keeps a quoted scalar quoted (is_quoted)
      return copy;
    }
    case YAML::NodeType::Sequence: {
      YAML::Node copy(YAML::NodeType::Sequence);
      for (const YAML::Node& item : node)
        copy.push_back(without_position(item));
      return copy;
    }
    case YAML::NodeType::Map: {
      YAML::Node copy(YAML::NodeType::Map);
      for (const auto& entry : node)
        copy.force_insert(without_position(entry.first), without_position(entry.second));
      return copy;
    }
    case YAML::NodeType::Null:
      return YAML::Node(YAML::NodeType::Null);
    default:
      return YAML::Node();
  }
}

YamlReader::YamlReader(YAML::Node node, std::string path, std::string file, YAML::Mark where)
    : node_(std::move(node)),
      path_(std::move(path)),
      file_(std::move(file)),
      mark_(node_.IsDefined() ? node_.Mark() : where) {}

void YamlReader::fail(const std::string& rule) const {
  throw ConfigError(file_, path_, written(node_), rule, line(), column());
}

void YamlReader::expect_map() const {
  if (!present()) fail("required key missing");
  if (!node_.IsMap() && !node_.IsNull()) fail("must be a map of keys, not " + kind_of(node_));
}

void YamlReader::check_keys(const std::vector<std::string>& allowed,
                            const std::vector<std::string>& foreign,
                            const std::string& foreign_rule) const {
  expect_map();
  if (node_.IsNull()) return;
  std::set<std::string> seen;
  const YAML::Node& map = node_;
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) fail("map keys must be plain names, not " + kind_of(entry.first));
    const std::string key = entry.first.Scalar();
    // Errors about a key point at the key.
    const YamlReader at_key(entry.first, path_.empty() ? key : path_ + "." + key, file_, mark_);
    if (!seen.insert(key).second)
      throw ConfigError(file_, at_key.path(), written(entry.second), "duplicate key", at_key.line(),
                        at_key.column());
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    if (std::find(foreign.begin(), foreign.end(), key) != foreign.end())
      throw ConfigError(file_, at_key.path(), "", foreign_rule, at_key.line(), at_key.column());
    throw ConfigError(file_, at_key.path(), "", unknown_key_rule(key, allowed), at_key.line(),
                      at_key.column());
  }
}

bool YamlReader::has(const std::string& key) const {
  expect_map();
  return child(key).present();
}

YamlReader YamlReader::child(const std::string& key) const {
  const std::string key_path = path_.empty() ? key : path_ + "." + key;
  if (!present() || !node_.IsMap())
    return YamlReader(YAML::Node(YAML::NodeType::Undefined), key_path, file_, mark_);
  const YAML::Node& map = node_;  // const look-up: never inserts the key
  return YamlReader(map[key], key_path, file_, mark_);
}

YamlReader YamlReader::require(const std::string& key) const {
  expect_map();
  YamlReader c = child(key);
  if (!c.present()) c.fail("required key missing");
  return c;
}

std::vector<std::string> YamlReader::keys() const {
  expect_map();
  std::vector<std::string> result;
  if (node_.IsNull()) return result;
  const YAML::Node& map = node_;
  for (const auto& entry : map)
    result.push_back(entry.first.Scalar());
  return result;
}

std::size_t YamlReader::sequence_size() const {
  if (!present()) fail("required key missing");
  if (node_.IsNull()) return 0;
  if (!node_.IsSequence()) fail("must be a sequence, not " + kind_of(node_));
  return node_.size();
}

YamlReader YamlReader::element(std::size_t index) const {
  const YAML::Node& sequence = node_;
  return YamlReader(sequence[index], path_ + "[" + std::to_string(index) + "]", file_, mark_);
}

void YamlReader::expect_scalar(const char* what) const {
  if (!present()) fail("required key missing");
  if (!node_.IsScalar()) fail(std::string("must be ") + what + ", not " + kind_of(node_));
}

bool YamlReader::is_word(const std::string& word) const {
  return present() && node_.IsScalar() && node_.Scalar() == word;
}

double YamlReader::number() const {
  expect_scalar("a number");
  if (is_quoted(node_)) fail("must be a number, not a quoted string");
  double x = 0.0;
  // YAML's own spellings of infinity and not-a-number are numbers, just not usable ones;
  // so are C's.
  static const std::set<std::string> non_finite = {".inf", "+.inf", "-.inf", ".nan",    "inf",
                                                   "+inf", "-inf",  "nan",   "infinity"};
  if (non_finite.count(lower(node_.Scalar())) > 0) fail("must be a finite number");
  if (!decode_number(node_, x)) fail("must be a number, not " + kind_of(node_));
  if (!std::isfinite(x)) fail("must be a finite number");
  return x;
}

double YamlReader::number(const Interval& range) const {
  const double x = number();
  if (!range.contains(x)) fail(range.rule());
  return x;
}

long long YamlReader::integer(long long min, long long max) const {
  // Bounds at the int limit or beyond are storage limits, not rules anyone needs to read.
  const bool bounded = max < std::numeric_limits<int>::max();
  const std::string range_rule =
      bounded ? "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]"
              : "must be an integer >= " + std::to_string(min);
  const std::string too_large = "must be an integer <= " + std::to_string(max);
  expect_scalar("an integer");
  if (is_quoted(node_)) fail("must be an integer, not a quoted string");
  const std::string& s = node_.Scalar();
  if (!is_decimal_integer(s)) {
    if (has_leading_zero(s)) fail("must be an integer written without leading zeros");
    double x;
    if (decode_number(node_, x))
      fail("must be an integer (a whole number written without a point)");
    fail("must be an integer, not " + kind_of(node_));
  }
  long long value = 0;
  // Decimal digits that yaml-cpp cannot convert do not fit in a long long.
  if (!YAML::convert<long long>::decode(node_, value)) fail(s[0] == '-' ? range_rule : too_large);
  if (value < min) fail(range_rule);
  if (value > max) fail(bounded ? range_rule : too_large);
  return value;
}

bool YamlReader::boolean() const {
  expect_scalar("true or false");
  // yaml-cpp's conversion also takes y and n; the words of is_boolean_word are the rule.
  bool value = false;
  if (is_quoted(node_) || !is_boolean_word(node_.Scalar()) ||
      !YAML::convert<bool>::decode(node_, value))
    fail("must be true or false");
  return value;
}

std::string YamlReader::text() const {
  if (!present()) fail("required key missing");
  if (node_.IsNull()) fail("must be a string, not null");
  if (!node_.IsScalar()) fail("must be a string, not " + kind_of(node_));
  return node_.as<std::string>();
}

std::string YamlReader::choice(const std::vector<std::string>& options) const {
  const std::string value = text();
  if (std::find(options.begin(), options.end(), value) != options.end()) return value;
  const std::string suggestion = closest_word(value, options);
  fail("must be one of: " + join(options) +
       (suggestion.empty() ? std::string() : "; did you mean '" + suggestion + "'?"));
}

Vec3 YamlReader::vec3() const {
  if (!present()) fail("required key missing");
  if (!node_.IsSequence()) fail("must be a 3-vector [x, y, z], not " + kind_of(node_));
  if (node_.size() != 3)
    fail("must be a 3-vector [x, y, z], not a sequence of " + std::to_string(node_.size()));
  return Vec3(element(0).number(), element(1).number(), element(2).number());
}

int YamlReader::count_or_auto() const {
  if (is_word("auto")) return 0;
  try {
    return static_cast<int>(integer(1, std::numeric_limits<int>::max()));
  } catch (const ConfigError& e) {
    throw ConfigError(e.file(), e.key(), e.value(), e.rule() + ", or auto", e.line(), e.column());
  }
}

std::optional<double> YamlReader::number_or_auto(const Interval& range) const {
  if (is_word("auto")) return std::nullopt;
  try {
    return number(range);
  } catch (const ConfigError& e) {
    throw ConfigError(e.file(), e.key(), e.value(), e.rule() + ", or auto", e.line(), e.column());
  }
}

void YamlReader::read(const std::string& key, double& out, const Interval& range) const {
  if (has(key)) out = child(key).number(range);
}

void YamlReader::read(const std::string& key, int& out, long long min, long long max) const {
  if (has(key)) out = static_cast<int>(child(key).integer(min, max));
}

void YamlReader::read(const std::string& key, bool& out) const {
  if (has(key)) out = child(key).boolean();
}

void YamlReader::read(const std::string& key, std::string& out) const {
  if (has(key)) out = child(key).text();
}

void YamlReader::read(const std::string& key, Vec3& out) const {
  if (has(key)) out = child(key).vec3();
}

}  // namespace fiberdem
