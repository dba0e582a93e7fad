// Deterministic, seeded mutations of an input text for the fuzz tests (models, scenarios,
// experiments): raw std::mt19937_64 output only (fixed by the standard), so a failing case can be
// rerun from its index.
#pragma once

#include <array>
#include <cctype>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "model/model_text.h"

namespace tiplab::testing {

inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform index in [0, n) from the raw 64-bit output (modulo bias below 1e-15 for small n).
inline std::size_t Pick(std::mt19937_64& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }

// Start and length of every number token in the text (digits with an optional sign, point and
// exponent, not part of a word), comments included.
inline std::vector<std::pair<std::size_t, std::size_t>> NumberTokens(const std::string& t) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  const auto is_word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  std::size_t i = 0;
  while (i < t.size()) {
    const bool starts = std::isdigit(static_cast<unsigned char>(t[i])) ||
                        ((t[i] == '-' || t[i] == '.') && i + 1 < t.size() &&
                         std::isdigit(static_cast<unsigned char>(t[i + 1])));
    if (starts && (i == 0 || !is_word(t[i - 1]))) {
      std::size_t j = i + 1;
      while (j < t.size() && std::string("0123456789.eE+-").find(t[j]) != std::string::npos) ++j;
      out.emplace_back(i, j - i);
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

enum class Mutation {
  kDeleteLine, kDuplicateLine, kReplaceNumber, kSwapLines, kTruncate, kInsertBytes,
  kChangeIndent, kCount
};
constexpr int kNumMutations = static_cast<int>(Mutation::kCount);
inline const char* MutationName(Mutation m) {
  switch (m) {
    case Mutation::kDeleteLine: return "delete line";
    case Mutation::kDuplicateLine: return "duplicate line";
    case Mutation::kReplaceNumber: return "replace number";
    case Mutation::kSwapLines: return "swap lines";
    case Mutation::kTruncate: return "truncate";
    case Mutation::kInsertBytes: return "insert bytes";
    case Mutation::kChangeIndent: return "change indentation";
    case Mutation::kCount: break;
  }
  return "?";
}

// Applies one mutation; `what` describes it for the failure message.
inline std::string Mutate(const std::string& text, Mutation kind, std::mt19937_64& rng, std::string* what) {
  std::vector<std::string> lines = SplitLines(text);
  const std::size_t n = lines.size();
  switch (kind) {
    case Mutation::kDeleteLine: {
      const std::size_t i = Pick(rng, n);
      *what = "delete line " + std::to_string(i + 1);
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
      return JoinLines(lines);
    }
    case Mutation::kDuplicateLine: {
      const std::size_t i = Pick(rng, n);
      *what = "duplicate line " + std::to_string(i + 1);
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
      return JoinLines(lines);
    }
    case Mutation::kReplaceNumber: {
      static const std::array<const char*, 12> kReplacements = {
          ".nan", ".inf", "-.inf", "-1", "0", "1e308", "-1e308", "1e-320", "garbage", "1..2",
          "0x1p3", "[1, 2]"};
      const auto tokens = NumberTokens(text);
      const auto tok = tokens[Pick(rng, tokens.size())];
      const std::string by = kReplacements[Pick(rng, kReplacements.size())];
      *what = "replace '" + text.substr(tok.first, tok.second) + "' at offset " +
              std::to_string(tok.first) + " by '" + by + "'";
      std::string out = text;
      out.replace(tok.first, tok.second, by);
      return out;
    }
    case Mutation::kSwapLines: {
      const std::size_t i = Pick(rng, n), j = Pick(rng, n);
      *what = "swap lines " + std::to_string(i + 1) + " and " + std::to_string(j + 1);
      std::swap(lines[i], lines[j]);
      return JoinLines(lines);
    }
    case Mutation::kTruncate: {
      const std::size_t at = Pick(rng, text.size() + 1);
      *what = "truncate at byte " + std::to_string(at);
      return text.substr(0, at);
    }
    case Mutation::kInsertBytes: {
      const std::size_t at = Pick(rng, text.size() + 1);
      const std::size_t count = 1 + Pick(rng, 8);
      std::string bytes;
      for (std::size_t k = 0; k < count; ++k) bytes += static_cast<char>(rng() & 0xff);
      *what = "insert " + std::to_string(count) + " random bytes at byte " + std::to_string(at);
      std::string out = text;
      out.insert(at, bytes);
      return out;
    }
    case Mutation::kChangeIndent: {
      const std::size_t i = Pick(rng, n);
      std::string& l = lines[i];
      const std::size_t indent = l.find_first_not_of(' ');
      const std::size_t was = indent == std::string::npos ? l.size() : indent;
      // New indentation 0..8 spaces, or a tab (which YAML forbids for indentation).
      const std::size_t choice = Pick(rng, 10);
      const std::string by = choice == 9 ? std::string("\t") : std::string(choice, ' ');
      *what = "indent line " + std::to_string(i + 1) + " by " +
              (choice == 9 ? std::string("a tab") : std::to_string(choice) + " spaces");
      l = by + l.substr(was);
      return JoinLines(lines);
    }
    case Mutation::kCount: break;
  }
  return text;
}


}  // namespace tiplab::testing
