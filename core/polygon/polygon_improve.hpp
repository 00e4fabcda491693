#pragma once
// Local improvement of a GA individual (the memetic step of the polygon GA; not
// in the thesis, whose GA is recovered with ga_improvement = none). Both
// functions work on the vertex list of polygon_error.hpp (increasing contour
// indices) with O(1) chord costs E2(a -> b) (ChordCost):
//  - repairVertexBudget: while n_d > budget, removes the vertex whose removal
//    raises E2 least, E2(a -> c) - E2(a -> b) - E2(b -> c) for neighbours a, c
//    (a heap over a cyclic list, O(n_d log n_d)); then, while n_d < budget,
//    splits the chord with the largest E2 at its best point
//    p = argmin E2(a -> p) + E2(p -> b). n_d ends equal to min(budget, N).
//  - shiftVertices: moves each vertex b to the position between its neighbours
//    a, c that minimises E2(a -> b) + E2(b -> c) (O(N) per pass), passes until
//    no vertex moves (at most max_passes). E2 never increases, n_d is unchanged.
#include <vector>

#include "common/enum_table.hpp"
#include "polygon/polygon_error.hpp"

namespace gw {

enum class GaImprovement {
  None,        ///< the thesis's GA (table 4.5): children are only evaluated
  RepairShift  ///< children are repaired to the vertex budget (error_nd) and their vertices shifted
};
inline constexpr auto kGaImprovementTable = makeEnumTable<GaImprovement>(
    "ga_improvement", {{GaImprovement::RepairShift, "repair_shift"}, {GaImprovement::None, "none"}});
constexpr const auto& enumTable(GaImprovement) { return kGaImprovementTable; }

/// See above. `vertices` increasing; budget >= 3. Returns increasing indices.
std::vector<int> repairVertexBudget(const ChordCost& cost, std::vector<int> vertices, int budget);
/// See above; `vertices` (increasing) is changed in place. Returns the passes run.
int shiftVertices(const ChordCost& cost, std::vector<int>& vertices, int max_passes = 8);

}  // namespace gw
