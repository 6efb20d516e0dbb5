#pragma once
// 64-bit FNV-1a (Fowler, Noll & Vo): the stable hash of names, parameters, experiments and files
// (std::hash is not stable across libraries or runs). One byte at a time: h = (h ^ byte) * prime.
// Incremental: hashing a, then b from the result, equals hashing a + b.
#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace urabench::core {

inline constexpr std::uint64_t kFnv1aPrime = 1099511628211ull;
// FNV's 64-bit offset basis.
inline constexpr std::uint64_t kFnv1aOffsetBasis = 14695981039346656037ull;
// The basis of the run hashes (params_hash, the experiment and identity hashes, case and table
// seeds): FNV's offset basis with its last digit missing, a slip in the first run directories.
// It hashes as well as any odd basis and is kept, so that the hashes, resume keys and seeds of
// every existing run stay what they are.
inline constexpr std::uint64_t kRunHashBasis = 1469598103934665603ull;

constexpr std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = kFnv1aOffsetBasis) noexcept {
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * kFnv1aPrime;
  return h;
}

// One field of a composite hash: the field's bytes, then a 0xff byte (which UTF-8 text never
// contains), so that ("ab", "c") and ("a", "bc") hash apart.
constexpr std::uint64_t fnv1a_field(std::uint64_t h, std::string_view field) noexcept {
  return fnv1a("\xff", fnv1a(field, h));
}

// A stable 64-bit seed from a run seed and the names of what it seeds (a case: dataset, split,
// image...; a table cell: kind, dataset, planner, metric): the run hash basis mixed with the
// scrambled run seed, then each name as an FNV-1a field, then splitmix64's finaliser so that
// neighbouring names give well-spread bits. The values are part of every run's records and tables
// (case seeds, bootstrap seeds): do not change them.
constexpr std::uint64_t seed_from_fields(std::uint64_t seed, std::initializer_list<std::string_view> fields) noexcept {
  std::uint64_t h = kRunHashBasis ^ (seed * 0x9E3779B97F4A7C15ull);
  for (const std::string_view f : fields) h = fnv1a_field(h, f);
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

static_assert(fnv1a("") == kFnv1aOffsetBasis);
static_assert(fnv1a("a") == 0xaf63dc4c8601ec8cull);  // FNV's published test vector
static_assert(fnv1a("foobar") == 0x85944171f73967e8ull);

}  // namespace urabench::core
