#pragma once
//! Reading short decimal numbers exactly without strtod: the OBJ reader's fast path. WebAssembly's
//! strtod (musl, with software long doubles) reads 2 million numbers in about 3 s in node here,
//! twenty times glibc's time.

#include <optional>
#include <string_view>

namespace ddg {

//! The double nearest the decimal `text` ([+-]digits[.digits][(e|E)[+-]digits]) when that can be had
//! with one exact IEEE operation: at most 2^53 as an integer of its significant digits and a power of
//! ten up to 10^22 (Clinger's fast path), so the result is strtod's to the bit. Nothing for anything
//! else (longer numbers, larger exponents, "nan", hexadecimal, junk): the caller asks strtod.
std::optional<double> readShortDecimal(std::string_view text);

}  // namespace ddg
