#include "ompl_formation/ocp/OcpResultWriter.h"

#include "ompl_formation/common/AtomicFile.h"
#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/ocp/MinimumTimeBound.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace ompl_formation
{
    namespace ocp
    {
        namespace
        {
            namespace fs = std::filesystem;

            // Points per mesh interval in trajectory.json's resampling (the between-node check's default).
            const int samplesPerInterval = 10;

            std::vector<std::string> columnNames(const Dynamics &d)
            {
                std::vector<std::string> names;
                for (int i = 0; i < d.stateDimension(); ++i)
                    names.push_back(d.stateName(i));
                for (int i = 0; i < d.inputDimension(); ++i)
                    names.push_back(d.inputName(i));
                return names;
            }

            void writeCsv(std::ostream &out, const PhaseTrajectory &traj)
            {
                out << "kind,tau,t";
                for (const std::string &name : columnNames(traj.dynamics()))
                    out << "," << name;
                out << "\n";
                out.precision(12);
                for (int j = 0; j < traj.points().rows(); ++j)
                {
                    const double tau = traj.pointTau(j);
                    out << (j % 2 == 0 ? "node" : "midpoint") << "," << tau << ","
                        << traj.startTime() + tau * traj.duration();
                    for (Eigen::Index c = 0; c < traj.points().cols(); ++c)
                        out << "," << traj.points()(j, c);
                    out << "\n";
                }
            }

            // Member \a key: {"t": [...], "z": [[...], ...]} from samples of tau.
            void writeSamples(JsonWriter &json, const std::string &key, const std::vector<double> &taus,
                              double start, double duration, const std::function<Eigen::VectorXd(double)> &at)
            {
                json.beginObject(key);
                Eigen::VectorXd t(static_cast<Eigen::Index>(taus.size()));
                for (std::size_t i = 0; i < taus.size(); ++i)
                    t[static_cast<Eigen::Index>(i)] = start + taus[i] * duration;
                json.field("t", t);
                json.beginArray("z");
                for (double tau : taus)
                {
                    json.beginArray();
                    for (const double v : at(tau))
                        json.value(v);
                    json.endArray();
                }
                json.endArray();
                json.endObject();
            }

            // Members shared by trajectory.json and summary.json.
            void writeHeader(JsonWriter &json, const OcpScenario &s, const OcpSolver::Result &r)
            {
                json.field("problem", s.name);
                json.field("solved", r.solved);
                json.field("converged", r.converged);
                json.field("cost", r.cost);
            }

            void writeTrajectory(std::ostream &out, const OcpScenario &s, const OcpSolver::Result &r)
            {
                JsonWriter json(out);
                json.beginObject();
                writeHeader(json, s, r);
                json.field("description", s.description);
                json.field("seed_reference", s.seedReference);
                json.beginObject("geometry");
                json.field("start", s.problem.startLower().head(2));
                json.field("goal", s.problem.endLower().head(2));
                json.beginArray("circles");
                for (const auto &c : s.circles)
                {
                    json.beginObject();
                    json.field("center", Eigen::VectorXd(c.centre));
                    json.field("radius", c.radius);
                    json.field("role", c.role);
                    json.field("phase", c.phase);
                    json.endObject();
                }
                json.endArray();
                json.beginArray("polygons");
                for (const auto &p : s.polygons)
                {
                    json.beginObject();
                    json.beginArray("vertices");
                    for (const auto &v : p.vertices)
                        json.beginArray().value(v.x()).value(v.y()).endArray();
                    json.endArray();
                    json.field("phase", p.phase);
                    json.field("weight", p.weight);
                    json.endObject();
                }
                json.endArray();
                json.endObject();

                json.beginArray("phases");
                double guessStart = 0.0;
                for (std::size_t k = 0; k < r.trajectories.size(); ++k)
                {
                    const PhaseTrajectory &traj = r.trajectories[k];
                    const Phase &phase = s.problem.phases()[k];
                    json.beginObject();
                    json.field("name", traj.name());
                    json.field("start_time", traj.startTime());
                    json.field("duration", traj.duration());
                    json.field("columns", columnNames(traj.dynamics()));
                    std::vector<double> taus;
                    for (int j = 0; j < traj.points().rows(); ++j)
                        taus.push_back(traj.pointTau(j));
                    writeSamples(json, "points", taus, traj.startTime(), traj.duration(),
                                 [&](double tau)
                                 {
                                     const auto it = std::find(taus.begin(), taus.end(), tau);
                                     return Eigen::VectorXd(traj.points().row(it - taus.begin()).transpose());
                                 });
                    std::vector<double> fine;
                    for (std::size_t i = 0; i + 1 < traj.mesh().size(); ++i)
                        for (int q = 0; q < samplesPerInterval; ++q)
                            fine.push_back(traj.mesh()[i] +
                                           (traj.mesh()[i + 1] - traj.mesh()[i]) * q / samplesPerInterval);
                    fine.push_back(1.0);
                    writeSamples(json, "samples", fine, traj.startTime(), traj.duration(),
                                 [&](double tau) { return traj.sample(tau); });
                    std::vector<double> guessTaus;
                    for (int i = 0; i < phase.nodes(); ++i)
                        guessTaus.push_back(static_cast<double>(i) / (phase.nodes() - 1));
                    // The guess the kept start began from (perturbed when a later start was kept).
                    const PhaseGuess &guess = k < r.guesses.size() ? r.guesses[k] : phase.guess();
                    writeSamples(json, "guess", guessTaus, guessStart, guess.duration(),
                                 [&](double tau) { return guess.at(tau, phase.pointSize()); });
                    guessStart += guess.duration();
                    json.endObject();
                }
                json.endArray();
                json.endObject();
                out << "\n";
            }

            template <typename T>
            Eigen::VectorXd asVector(const std::vector<T> &values)
            {
                Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
                for (std::size_t i = 0; i < values.size(); ++i)
                    v[static_cast<Eigen::Index>(i)] = values[i];
                return v;
            }

            void writeSummary(std::ostream &out, const OcpScenario &s, const OcpSolver::Result &r,
                              const std::vector<std::string> &files)
            {
                JsonWriter json(out);
                json.beginObject();
                writeHeader(json, s, r);
                json.field("solve_time_s", r.seconds);
                json.field("solve_cpu_s", r.cpuSeconds);
                json.field("iterations", r.iterations);
                Eigen::VectorXd durations(static_cast<Eigen::Index>(r.trajectories.size()));
                for (std::size_t k = 0; k < r.trajectories.size(); ++k)
                    durations[static_cast<Eigen::Index>(k)] = r.trajectories[k].duration();
                json.field("phase_durations", durations);
                json.field("max_constraint_violation", r.maxViolation);
                const MinimumTimeBound bound(s);
                if (bound.applicable())
                {
                    json.field("cost_lower_bound", bound.cost());
                    json.field("phase_duration_lower_bounds", asVector(bound.phaseDurations()));
                }
                else
                {
                    json.null("cost_lower_bound");
                    json.field("cost_lower_bound_reason", bound.reason());
                }
                const OcpSolver::MultiStart &multi = s.solver.multiStart;
                json.beginObject("multi_start");
                json.field("starts", static_cast<int>(r.starts.size()));
                json.field("seed", static_cast<unsigned long>(multi.seed));
                json.field("position_sigma", multi.positionSigma);
                json.field("duration_sigma", multi.durationSigma);
                json.field("kept", static_cast<unsigned long>(r.kept));
                json.beginArray("runs");
                for (std::size_t k = 0; k < r.starts.size(); ++k)
                {
                    const OcpSolver::Start &start = r.starts[k];
                    json.beginObject();
                    json.field("start", static_cast<unsigned long>(k));
                    json.field("solved", start.solved);
                    json.field("converged", start.converged);
                    json.field("cost", start.cost);
                    json.field("iterations", start.iterations);
                    json.field("rounds", start.rounds);
                    json.field("seconds", start.seconds);
                    json.field("cpu_seconds", start.cpuSeconds);
                    json.field("max_constraint_violation", start.maxViolation);
                    json.endObject();
                }
                json.endArray();
                json.endObject();
                const OcpSolver::Round &last = r.rounds.back();
                json.field("between_node_violation", last.between.violation);
                json.field("worst_constraint", last.between.constraint);
                json.field("node_violation", last.nodeViolation);
                json.field("check_subsamples", s.solver.checkSubsamples);
                json.field("check_tolerance", s.solver.checkTolerance);
                json.beginArray("rounds");
                for (const OcpSolver::Round &round : r.rounds)
                {
                    json.beginObject();
                    json.field("nodes", asVector(round.nodes));
                    json.field("variables", round.variables);
                    json.field("constraints", round.constraints);
                    json.field("status", round.status);
                    json.field("iterations", round.iterations);
                    json.field("cost", round.cost);
                    json.field("node_violation", round.nodeViolation);
                    json.field("between_node_violation", round.between.violation);
                    json.field("seconds", round.seconds);
                    json.endObject();
                }
                json.endArray();
                json.beginArray("seed_results");
                for (const auto &seed : s.seedResults)
                {
                    json.beginObject();
                    json.field("software", seed.software);
                    json.field("cost", seed.cost);
                    json.field("time_s", seed.seconds);
                    json.field("calls", seed.calls);
                    json.endObject();
                }
                json.endArray();
                json.field("files", files);
                json.endObject();
                out << "\n";
            }
        }  // namespace

        std::vector<std::string> OcpResultWriter::write(const OcpScenario &scenario,
                                                        const OcpSolver::Result &result,
                                                        const std::string &directory)
        {
            if (result.rounds.empty())
                throw std::runtime_error("OcpResultWriter: the result has no solve");
            const fs::path dir(directory);
            fs::create_directories(dir);
            // Every file is written under a temporary name first; renamed together at the end,
            // summary.json last: its presence means the set is complete.
            std::vector<std::string> names;  // the run's files, as summary.json lists them
            for (std::size_t k = 0; k < result.trajectories.size(); ++k)
                names.push_back("phase_" + std::to_string(k + 1) + ".csv");
            names.insert(names.end(), {"trajectory.json", "summary.json"});
            std::vector<std::unique_ptr<AtomicFile>> pending;
            std::vector<std::string> written;
            const auto open = [&](const std::string &name) -> std::ostream &
            {
                pending.push_back(std::make_unique<AtomicFile>((dir / name).string()));
                written.push_back((dir / name).string());
                return pending.back()->stream();
            };
            for (std::size_t k = 0; k < result.trajectories.size(); ++k)
                writeCsv(open(names[k]), result.trajectories[k]);
            writeTrajectory(open("trajectory.json"), scenario, result);
            writeSummary(open("summary.json"), scenario, result, names);
            for (const auto &file : pending)
                file->commit();
            return written;
        }
    }  // namespace ocp
}  // namespace ompl_formation
