#include "junction/planners/scenario/Trajectory.h"

#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace junction::planners
{
    namespace
    {
        bool samePose(const Pose &a, const Pose &b)
        {
            return a.x == b.x && a.y == b.y && a.theta == b.theta;
        }
    } // namespace

    double RobotTrajectory::pathLength() const
    {
        double total = 0.0;
        for (std::size_t k = 1; k < waypoints.size(); ++k)
            total += std::hypot(waypoints[k].pose.x - waypoints[k - 1].pose.x,
                                waypoints[k].pose.y - waypoints[k - 1].pose.y);
        return total;
    }

    Pose RobotTrajectory::poseAt(double t) const
    {
        return poseAt(t, std::upper_bound(waypoints.begin(), waypoints.end(), t,
                                          [](double v, const Waypoint &w) { return v < w.t; }));
    }

    Pose RobotTrajectory::poseAt(double t, std::vector<Waypoint>::const_iterator next) const
    {
        if (waypoints.empty())
            throw std::logic_error("trajectory of robot " + id + " is empty");
        if (t <= waypoints.front().t)
            return waypoints.front().pose;
        if (t >= waypoints.back().t)
            return waypoints.back().pose;
        const Waypoint &a = *(next - 1);
        const Waypoint &b = *next;
        const double s = (t - a.t) / (b.t - a.t);
        return {a.pose.x + s * (b.pose.x - a.pose.x), a.pose.y + s * (b.pose.y - a.pose.y),
                normalizeAngle(a.pose.theta + s * angleDifference(a.pose.theta, b.pose.theta))};
    }

    std::vector<RobotTrajectory> startTrajectories(const std::vector<RobotSpec> &robots, const CompositePoses &steps,
                                                   const std::string &what)
    {
        const std::size_t n = robots.size();
        if (steps.empty())
            throw PlanningError(what + ": empty composite path");
        for (const auto &step : steps)
            if (step.size() != n)
                throw PlanningError(what + ": a composite step does not have one pose per robot");
        std::vector<RobotTrajectory> out(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            out[i].id = robots[i].id;
            out[i].length = robots[i].length;
            out[i].width = robots[i].width;
            out[i].maxSpeed = robots[i].maxSpeed;
            out[i].waypoints.reserve(steps.size());
            out[i].waypoints.push_back({0.0, steps[0][i]});
        }
        return out;
    }

    std::vector<RobotTrajectory> buildTrajectories(const std::vector<RobotSpec> &robots, const CompositePoses &steps)
    {
        const std::size_t n = robots.size();
        std::vector<RobotTrajectory> out = startTrajectories(robots, steps, "trajectories");
        double t = 0.0;
        for (std::size_t k = 1; k < steps.size(); ++k)
        {
            double duration = 0.0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const double len = std::hypot(steps[k][i].x - steps[k - 1][i].x, steps[k][i].y - steps[k - 1][i].y);
                duration = std::max(duration, len / robots[i].maxSpeed);
            }
            t += duration;
            for (std::size_t i = 0; i < n; ++i)
                out[i].waypoints.push_back({t, steps[k][i]});
        }
        for (auto &trajectory : out)
        {
            auto &w = trajectory.waypoints;
            while (w.size() > 1 && samePose(w[w.size() - 1].pose, w[w.size() - 2].pose))
                w.pop_back();
        }
        return out;
    }

    CompositePoses compositePoses(const std::vector<RobotTrajectory> &trajectories)
    {
        std::vector<double> times;
        for (const RobotTrajectory &t : trajectories)
            for (const Waypoint &w : t.waypoints)
                times.push_back(w.t);
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
        // poseAt(t) of each trajectory, its search replaced by a walk (firstAfter): the times rise.
        std::vector<std::vector<Waypoint>::const_iterator> next;
        for (const RobotTrajectory &tr : trajectories)
            next.push_back(tr.waypoints.begin());
        CompositePoses steps;
        steps.reserve(times.size());
        for (double t : times)
        {
            std::vector<Pose> poses;
            poses.reserve(trajectories.size());
            for (std::size_t i = 0; i < trajectories.size(); ++i)
            {
                next[i] = trajectories[i].firstAfter(t, next[i]);
                poses.push_back(trajectories[i].poseAt(t, next[i]));
            }
            steps.push_back(std::move(poses));
        }
        return steps;
    }

    std::size_t waitCount(const RobotTrajectory &trajectory)
    {
        std::size_t waits = 0;
        const auto &w = trajectory.waypoints;
        for (std::size_t k = 1; k < w.size(); ++k)
            waits += samePose(w[k].pose, w[k - 1].pose) ? 1 : 0;
        return waits;
    }

    RobotTrajectory finalRunAtFullSpeed(const RobotTrajectory &trajectory)
    {
        RobotTrajectory out = trajectory;
        auto &w = out.waypoints;
        std::size_t from = 0; // the waypoint the last run starts at
        for (std::size_t k = 1; k < w.size(); ++k)
            if (samePose(w[k].pose, w[k - 1].pose))
                from = k;
        for (std::size_t k = from + 1; k < w.size(); ++k)
        {
            const double d = std::hypot(w[k].pose.x - w[k - 1].pose.x, w[k].pose.y - w[k - 1].pose.y);
            const double old = trajectory.waypoints[k].t - trajectory.waypoints[k - 1].t;
            w[k].t = w[k - 1].t + (d > 0.0 ? std::min(old, d / out.maxSpeed) : old);
        }
        return out;
    }
} // namespace junction::planners
