#pragma once
// Conservative checks of continuous footprint motions, without OMPL. A motion moves the centre on
// the straight segment and turns the heading linearly along the shorter arc (docs/planning.md); several
// robots move synchronously, all at the same fraction t in [0, 1] of their motions.
//
// Guarantee. Over a motion no point of a footprint with half diagonal rho moves farther than
// D = |dp| + |dtheta| * rho. Sampled at n equal steps, every instant lies within half a step of a
// sample, where each point is within delta/2 = D / (2n) of its place; so the footprint at any instant
// lies inside the sample footprint grown by delta/2 on every side. Checking the grown footprints at
// the n + 1 samples therefore never misses a contact (never optimistic); it may reject motions whose
// exact clearance stays below delta <= maxStep (conservative).

#include "junction/planners/scenario/Geometry.h"

#include <vector>

namespace junction::planners
{
    class ObstacleMap;

    /** Centre on the segment, heading along the shorter arc; t in [0, 1]. */
    Pose poseOnMotion(const Pose &from, const Pose &to, double t);

    /** Half diagonal of a length x width footprint: every footprint point is within it of the centre. */
    double halfDiagonal(double length, double width);

    /** Bound on the distance any footprint point travels over the motion: |dp| + |dtheta| * reach. */
    double displacementBound(const Pose &from, const Pose &to, double reach);

    /** One robot's motion with its footprint size. A wait has from == to. */
    struct FootprintMotion
    {
        Pose from;
        Pose to;
        double length = 3.2;
        double width = 0.8;
    };

    /** Steps so that no footprint point of any of the motions moves more than maxStep per step (>= 1). */
    unsigned sampleSteps(const std::vector<FootprintMotion> &motions, double maxStep);

    /** Conservative robot-versus-map test of one motion (both end poses included). */
    bool motionValidOnMap(const ObstacleMap &map, const FootprintMotion &motion, double maxStep);

    /** Exact minimum over t in [0, 1] of the distance between the two centres (synchronized motions). */
    double closestCentreApproach(const FootprintMotion &a, const FootprintMotion &b);

    /** Conservative test of two synchronized motions: true when their footprints may overlap at some
        instant. Broad phase: the exact closest approach of the bounding circles over the whole
        motion, then per sample (circles grown by the sampling inflation). */
    bool motionsMayCollide(const FootprintMotion &a, const FootprintMotion &b, double maxStep);
} // namespace junction::planners
