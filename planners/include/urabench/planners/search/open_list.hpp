#pragma once
// The OPEN list of every search whose key is a TotalFKey (URA*, URD*'s URA* tree, RRA*, D* Lite):
// a 4-ary indexed heap whose entry is the 16-byte key itself (four children share a cache line).
// The key is a total order that names its state, so the pop sequence does not depend on the
// heap's layout (ordered_key.hpp); docs/benchmarks.md has the measurements behind both choices.
#include <functional>

#include "urabench/planners/search/indexed_heap.hpp"
#include "urabench/planners/search/ordered_key.hpp"

namespace urabench::planners::search {

using OpenList = IndexedHeap<TotalFKey, std::less<TotalFKey>, 4>;

}  // namespace urabench::planners::search
