#pragma once
// A bound on the nesting of TOML keys, checked before a configuration is parsed: toml++
// bounds nested arrays and inline tables (256) but recurses once per part of a dotted key or
// table header, and a long one (`a.a.a...`, 80 KB) overflows the stack.

#include <cstddef>
#include <optional>
#include <string_view>

namespace tmbs::config {

/// The most parts a dotted key or a table header may have (`a.b.c` has 3); the TMBS's
/// deepest is geometry.joints.base (3).
inline constexpr std::size_t kMaxKeyParts = 64;

/// The line (from 1) of the first key or table header with more than kMaxKeyParts parts,
/// found by a scan that skips strings and comments; nullopt when there is none.
std::optional<std::size_t> find_too_deep_key(std::string_view toml_text);

}  // namespace tmbs::config
