#ifndef OMPL_FORMATION_COMMON_SRC_IPOPT_SESSION_
#define OMPL_FORMATION_COMMON_SRC_IPOPT_SESSION_

#include <IpIpoptApplication.hpp>

#include <string>

namespace ompl_formation
{
    /** \brief One Ipopt application, set up the one way the library's two Ipopt users (smoothing/ and
        ocp/) need it (private to the library): no banner; ./ipopt.opt never read, so results do not
        depend on the working directory; exceptions thrown in the NLP's callbacks rethrown to the
        caller instead of becoming Ipopt's Unrecoverable_Exception; Initialize() (initialize()) checked; an
        option Ipopt rejects is an error naming it. Also the one table of Ipopt's status names. */
    class IpoptSession
    {
      public:
        /** \brief A fresh application with these settings; \a who names the user in messages (e.g.
            "IpoptSmoother"). Set the options, then initialize(). */
        explicit IpoptSession(std::string who);

        /** \brief Initializes the application with the options set so far (Ipopt reads print_level
            here, so set options first). \throws std::runtime_error if Ipopt fails to initialize. */
        void initialize();

        /** \brief The application. */
        Ipopt::IpoptApplication &app() { return *app_; }
        /** \brief Its options. */
        Ipopt::OptionsList &options() { return *app_->Options(); }

        /** \brief Sets option \a name. \throws std::invalid_argument "WHO: Ipopt rejects option NAME =
         * VALUE". */
        void set(const std::string &name, const std::string &value);
        /** \brief See set(const std::string &, const std::string &). */
        void set(const std::string &name, int value);
        /** \brief See set(const std::string &, const std::string &). */
        void set(const std::string &name, double value);
        /** \brief Sets option \a name from text, as Ipopt's type of the option reads it: an integer, a
            number, else a string (how option files and scenario files give them). \throws
            std::invalid_argument as set(). */
        void setFromText(const std::string &name, const std::string &value);

        /** \brief Bound \a b as an NLP adapter hands it to Ipopt: an infinite bound as Ipopt's "none"
            (|bound| >= nlp_lower/upper_bound_inf, 1e19 by default), so that its bound detection does not
            depend on how it treats infinity; a finite bound as it is. */
        static double bound(double b);

        /** \brief Ipopt's name of \a status, e.g. "Solve_Succeeded". */
        static std::string statusName(Ipopt::ApplicationReturnStatus status);
        /** \brief The same names for the solver's own return code (finalize_solution's). */
        static std::string statusName(Ipopt::SolverReturn status);

      private:
        /** Throws the rejection of \a name = \a value unless \a accepted. */
        void require(bool accepted, const std::string &name, const std::string &value) const;

        Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
        std::string who_;
    };
}  // namespace ompl_formation

#endif
