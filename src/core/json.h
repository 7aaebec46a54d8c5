#pragma once
//! JSON written in order, for the CLI's bench report and the page's state: numbers to the fewest
//! digits that read back to the same double, strings escaped. Our own rather than nlohmann-json:
//! out of memory while it built an object, nlohmann 3.11.2 crashed in json_value::destroy
//! (out_of_memory_tests' bench case), where this throws std::bad_alloc and leaves nothing behind.

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

namespace ddg {

class JsonWriter {
public:
  JsonWriter& beginObject() { return open('{'); }
  JsonWriter& endObject() { return close('}'); }
  JsonWriter& beginArray() { return open('['); }
  JsonWriter& endArray() { return close(']'); }
  //! An object's key; its value follows.
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double x);  //!< null where x is not finite
  template <class T>
  requires(std::is_integral_v<T> && !std::is_same_v<T, bool>) JsonWriter& value(T i) {
    return integer(std::int64_t(i));
  }
  JsonWriter& value(bool b);
  JsonWriter& null();
  //! key(k).value(v)
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    return key(k).value(v);
  }
  const std::string& text() const { return out_; }

private:
  JsonWriter& integer(std::int64_t i);
  JsonWriter& open(char c);
  JsonWriter& close(char c);
  void separate();  // a comma before a value or key that follows another
  std::string out_;
};

}  // namespace ddg
