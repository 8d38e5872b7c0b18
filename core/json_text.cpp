// JSON text -> document with located errors (see json_text.h). On failure the text is read a second time
// with a SAX handler that follows the key path, so that the error names the key as well as the line/column.
#include "core/json_text.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <unordered_set>
#include <vector>

#include "core/error.h"

namespace rtb {

namespace {

using json = nlohmann::json;

// Follows the path of the value being read; on the first error records the byte offset and that path, and (when
// asked) stops at the first key met twice in one object, recording its path.
class PathTracker : public nlohmann::json_sax<json> {
 public:
  explicit PathTracker(bool stop_at_duplicate_key = false) : stop_at_duplicate_(stop_at_duplicate_key) {}
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    if (!stop_at_duplicate_ || frames_.back().keys.insert(k).second) return true;
    duplicate_ = current_path();  // a key met twice in one object: JSON readers keep only one of the two
    return false;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception&) override {
    position_ = position;
    token_ = token;
    path_ = current_path();
    return false;
  }

  std::size_t position() const { return position_; }
  const std::string& token() const { return token_; }
  const std::string& path() const { return path_; }
  const std::string& duplicate() const { return duplicate_; }

 private:
  struct Frame {
    bool array = false;
    long index = -1;  // elements of an array begun so far, minus one
    std::string key;
    std::unordered_set<std::string> keys;  // of an object, met so far
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  bool open(bool array) {
    value();
    frames_.push_back({array, -1, {}, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  // The innermost frame holds the value that failed: for an array, the element after the last one begun.
  std::string current_path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const auto& f = frames_[i];
      const bool innermost = i + 1 == frames_.size();
      if (f.array) p += "[" + std::to_string(innermost ? f.index + 1 : f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }
  bool stop_at_duplicate_ = false;
  std::vector<Frame> frames_;
  std::size_t position_ = 0;
  std::string token_, path_, duplicate_;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line L, column C: " prefix.
std::string plain_message(const json::exception& e) {
  std::string w = e.what();
  const auto end = w.find("] ");
  if (end != std::string::npos) w = w.substr(end + 2);
  const auto at = w.find(": ");
  return w.rfind("parse error at line", 0) == 0 && at != std::string::npos ? w.substr(at + 2) : w;
}

// A key written twice in one object would silently lose one of its values: refused, naming the key path.
void refuse_duplicate_keys(const std::string& text, const std::string& origin) {
  PathTracker tracker(true);
  json::sax_parse(text, &tracker);
  if (tracker.duplicate().empty()) return;
  throw ConfigError(fmt::format("{} ({}): the key appears twice in the same object, and only one of its values "
                                "would be used; keep one",
                                origin, tracker.duplicate()));
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& origin) {
  try {
    json doc = json::parse(text);
    refuse_duplicate_keys(text, origin);
    return doc;
  } catch (const json::exception& e) {  // parse_error, or out_of_range 406 (a number overflowing a double)
    PathTracker tracker;
    json::sax_parse(text, &tracker);
    // Line and column (from 1) of the byte where reading stopped.
    const std::size_t stop = std::min(tracker.position(), text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < stop; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    const std::string where = fmt::format("{}: line {}, column {}{}", origin, line, column,
                                          tracker.path().empty() ? "" : " (" + tracker.path() + ")");
    if (e.id == 406) {
      throw ConfigError(fmt::format("{}: the number {} does not fit in a double (magnitude above 1.8e308); write "
                                    "a finite value in the key's unit",
                                    where, tracker.token()));
    }
    // nlohmann's token runs from the last good value to where reading stopped: its last letter is the culprit's first.
    const char last = tracker.token().empty() ? ' ' : char(std::tolower(tracker.token().back()));
    const bool looks_non_finite = last == 'n' || last == 'i';
    throw ConfigError(where + ": not valid JSON: " + plain_message(e) +
                      (looks_non_finite ? " (NaN and Infinity are not JSON numbers: write a finite value)" : ""));
  }
}

}  // namespace rtb
