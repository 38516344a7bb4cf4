// What each quadtree level keeps. Refinement is REPLACE: a tile holds a complete, coarser picture
// of its area (ground, the taller buildings with simplified footprints, the wider streets) and its
// four children replace it. Its geometric error is measured from what it leaves out or changes:
//   - a dropped building: its roof height (the farthest its surface is from the shown ground);
//   - a simplified footprint: the largest distance of a dropped vertex from the new outline;
//   - a dropped street ribbon or flat area: half its width, the farthest any of its points lies
//     from a point that keeps its colour (flat layers are centimetres high, so their error is
//     one of colour, not of shape).
// The leaves hold everything unsimplified: error 0.

export interface LevelPolicy {
  /** Buildings whose roof is lower than this are left out. */
  minBuildingHeight: number;
  /** Douglas-Peucker tolerance for footprints, metres. */
  simplifyM: number;
  /** Streets narrower than this are left out (Infinity: no streets). */
  minStreetWidth: number;
  /** Flat areas whose smaller side is under this are left out. */
  minFlatSize: number;
}

/** Policies of the inner levels, root first; deeper levels are leaves with full detail. */
export const LEVEL_POLICIES: readonly LevelPolicy[] = [
  { minBuildingHeight: 20, simplifyM: 4, minStreetWidth: Infinity, minFlatSize: 40 },
  { minBuildingHeight: 12, simplifyM: 2, minStreetWidth: 9, minFlatSize: 20 },
  { minBuildingHeight: 6, simplifyM: 1, minStreetWidth: 5, minFlatSize: 8 },
];

/** Full detail: what leaves use. */
export const FULL_DETAIL: LevelPolicy = { minBuildingHeight: 0, simplifyM: 0, minStreetWidth: 0, minFlatSize: 0 };

export function policyForLevel(level: number, maxDepth: number): LevelPolicy {
  return level >= maxDepth || level >= LEVEL_POLICIES.length ? FULL_DETAIL : LEVEL_POLICIES[level];
}
