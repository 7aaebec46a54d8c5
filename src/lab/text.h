#pragma once
//! Reading and writing the text of links: fields, numbers read leniently, percent-encoding.

#include <string>
#include <string_view>
#include <vector>

namespace lab {

//! The parts of `s` between the separators (none after a last one). Not through a stringstream:
//! out of memory, getline sets the stream's badbit instead of throwing.
std::vector<std::string> split(std::string_view s, char sep);

//! The integer `text` begins with (0 where none), clamped to [lo, hi] (strtoll: out of range, its limit).
long long clampedInteger(const std::string& text, long long lo, long long hi);
//! The unsigned integer `text` begins with (0 where none), as strtoull reads it.
unsigned long long leadingUnsigned(const std::string& text);
//! The number `text` begins with (0 where none), as strtod reads it.
double leadingNumber(const std::string& text);
//! The number `text` is, whole, where it is one and finite in float's range.
bool finiteFloat(const std::string& text, float& out);

//! Letters, digits and . - _ as they are; every other byte as %XX.
std::string percentEncoded(std::string_view text);
//! %XX as its byte; the rest as it is.
std::string percentDecoded(std::string_view text);

//! x to 17 significant digits (the same double read back), where x is finite; 0 elsewhere.
std::string exactNumber(double x);

}  // namespace lab
