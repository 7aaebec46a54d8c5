#pragma once
//! Reading decimal numbers of up to 19 significant digits exactly without strtod: the OBJ reader's
//! fast path: WebAssembly's strtod (musl, with software long doubles) is many times slower than
//! glibc's (docs/obj.md).

#include <optional>
#include <string_view>

namespace ddg {

//! The double nearest the decimal `text` ([+-]digits[.digits][(e|E)[+-]digits]), ties to even — strtod's
//! answer to the bit — when its significant digits fit in 64 bits and its power of ten is at most
//! 10^±19 (10^±22 for up to 2^53): one exact IEEE operation where that suffices (Clinger's fast
//! path), else exact 128-bit integer arithmetic. Nothing for anything else (20 or more digits,
//! larger exponents, "nan", hexadecimal, junk): the caller asks strtod.
std::optional<double> readShortDecimal(std::string_view text);

}  // namespace ddg
