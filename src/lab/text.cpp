#include "text.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lab {

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> parts;
  for (std::size_t begin = 0; begin < s.size();) {
    const std::size_t end = std::min(s.find(sep, begin), s.size());
    parts.emplace_back(s.substr(begin, end - begin));
    begin = end + 1;
  }
  return parts;
}

long long clampedInteger(const std::string& text, long long lo, long long hi) {
  return std::clamp<long long>(std::strtoll(text.c_str(), nullptr, 10), lo, hi);
}

unsigned long long leadingUnsigned(const std::string& text) { return std::strtoull(text.c_str(), nullptr, 10); }

double leadingNumber(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

bool finiteFloat(const std::string& text, float& out) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(std::abs(x) <= FLT_MAX)) return false;
  out = float(x);
  return true;
}

std::string percentEncoded(std::string_view text) {
  std::string out;
  for (const unsigned char c : text) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' ||
        c == '_') {
      out += char(c);
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      out += escaped;
    }
  }
  return out;
}

std::string percentDecoded(std::string_view text) {
  auto digit = [](char c) {
    return c >= '0' && c <= '9'   ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : -1;
  };
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() && digit(text[i + 1]) >= 0 && digit(text[i + 2]) >= 0) {
      out += char(16 * digit(text[i + 1]) + digit(text[i + 2]));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string exactNumber(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", std::isfinite(x) ? x : 0.0);
  return buf;
}

}  // namespace lab
