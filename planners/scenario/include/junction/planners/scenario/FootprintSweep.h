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

    /** The resolution maxStep of the conservative checks wherever none is given: the centralized
        problem, the lattices, dRRT*, prioritized planning and the lattice problem's max_step. */
    constexpr double defaultMaxStep = 0.1;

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

    /** What SweepSamples of the one motion {m} gives (steps(), inflation(0), grownReach(0)), the same
        values without its allocations: the retiming makes one for every item it tests. */
    struct SingleSweepSampling
    {
        unsigned steps;
        double inflation;
        double grownReach;
    };
    SingleSweepSampling singleSweepSampling(const FootprintMotion &m, double maxStep);

    /** The samples of the guarantee above for synchronized motions, the one sampling every
        conservative check uses: n = sampleSteps(motions, maxStep) equal steps, sample k at
        t = k / n, motion i's footprint grown by D_i / (2n). Keeps a reference to `motions`. */
    class SweepSamples
    {
    public:
        SweepSamples(const std::vector<FootprintMotion> &motions, double maxStep);

        unsigned steps() const
        {
            return steps_;
        }
        double fraction(unsigned k) const
        {
            return static_cast<double>(k) / steps_;
        }
        /** How far motion i's footprint is grown on every side: D_i / (2n). */
        double inflation(std::size_t i) const
        {
            return inflation_[i];
        }
        /** Half diagonal of motion i's grown footprint. */
        double grownReach(std::size_t i) const;
        /** Motion i's grown footprint at sample k. */
        OrientedBox footprint(std::size_t i, unsigned k) const;

        /** Walks k = 0..n in order, handing accept(k, boxes) every motion's grown footprint at
            sample k (boxes[i] for motion i), and stops at the first sample it refuses: returns that
            k, or n + 1 when every sample is accepted. */
        template <class Accept> unsigned firstRejected(Accept accept) const
        {
            std::vector<OrientedBox> boxes(motions_.size());
            for (unsigned k = 0; k <= steps_; ++k)
            {
                for (std::size_t i = 0; i < motions_.size(); ++i)
                    boxes[i] = footprint(i, k);
                if (!accept(k, static_cast<const std::vector<OrientedBox> &>(boxes)))
                    return k;
            }
            return steps_ + 1;
        }

    private:
        const std::vector<FootprintMotion> &motions_;
        unsigned steps_;
        std::vector<double> inflation_;
    };

    /** Conservative robot-versus-map test of one motion (both end poses included). */
    bool motionValidOnMap(const ObstacleMap &map, const FootprintMotion &motion, double maxStep);

    /** Exact minimum over t in [0, 1] of the distance between the two centres (synchronized motions). */
    double closestCentreApproach(const FootprintMotion &a, const FootprintMotion &b);

    /** closestCentreApproach(a, b) >= r in squared form, without hypot: the broad phase of every
        composite step of dRRT* (CompositeConflicts), where hypot dominated. */
    bool centresStayApart(const FootprintMotion &a, const FootprintMotion &b, double r);

    /** Conservative test of two synchronized motions: true when their footprints may overlap at some
        instant. Broad phase: the exact closest approach of the bounding circles over the whole
        motion, then per sample (circles grown by the sampling inflation). */
    bool motionsMayCollide(const FootprintMotion &a, const FootprintMotion &b, double maxStep);
    /** The same, given reachA and reachB, halfDiagonal of each footprint (callers that check one
        robot against many keep them; the overload above remembers the last ones per thread). */
    bool motionsMayCollide(const FootprintMotion &a, double reachA, const FootprintMotion &b, double reachB,
                           double maxStep);
} // namespace junction::planners
