#ifndef OMPL_FORMATION_OCP_GUESS_PERTURBATION_
#define OMPL_FORMATION_OCP_GUESS_PERTURBATION_

#include "ompl_formation/ocp/MultiPhaseProblem.h"

#include <cstdint>
#include <random>

namespace ompl_formation
{
    namespace ocp
    {
        /** \brief Seeded random perturbation of a problem's initial guess, for the multi-start of
            OcpSolver (Options::MultiStart).

            Law of one draw: every waypoint of the phases' guess paths (PhaseGuess::path()) except the
            problem's start (first point of phase 1) and end (last point of the last phase) moves by an
            offset with independent N(0, positionSigma^2) coordinates (L); the last point of phase k and
            the first point of phase k + 1 (the guessed phase boundary) move by the same offset, so the
            guess stays continuous. Each phase's guessed duration T^k is multiplied by exp(durationSigma
            xi_k), xi_k ~ N(0, 1): log-normal, so it stays positive and its median is unchanged; the
            solver then clamps it to the duration bounds as usual. Guesses made from samples (no path)
            get the duration factor only. The perturbed path is flown at constant speed again
            (PhaseGuess::fromPath), so the guessed velocities follow the moved segments.

            Draws come from one std::mt19937_64 seeded with the user seed, in a fixed order (phase by
            phase: each moved waypoint's coordinates, then the phase's duration factor), so the k-th
            draw depends only on the seed and k. std::normal_distribution's algorithm belongs to the
            standard library, so the same seed gives the same guesses with the same library build. */
        class GuessPerturbation
        {
          public:
            /** \brief Perturbation seeded with \a seed; \a positionSigma (L) and \a durationSigma
                (dimensionless, log scale) >= 0; throws std::invalid_argument otherwise. */
            GuessPerturbation(std::uint64_t seed, double positionSigma, double durationSigma);

            /** \brief A copy of \a problem whose phase guesses are perturbed by the next draw. */
            MultiPhaseProblem next(const MultiPhaseProblem &problem);

          private:
            std::mt19937_64 rng_;
            double positionSigma_;
            double durationSigma_;
        };
    }  // namespace ocp
}  // namespace ompl_formation

#endif
