#ifndef OMPL_FORMATION_SMOOTHING_DECOMPOSITION_
#define OMPL_FORMATION_SMOOTHING_DECOMPOSITION_

namespace ompl_formation
{
    /** \brief How a smoother splits the problem over the spacecraft (both smoothers use it). */
    enum class Decomposition
    {
        Joint,          ///< one program over every spacecraft (the coupled constraints' exact optimum)
        PerSpacecraft,  ///< the seed's (section 2.2.2): one program per spacecraft, the others fixed, swept
        Automatic       ///< the smoother's choice by size and dynamics model (Smoother::decompositionFor())
    };
}  // namespace ompl_formation

#endif
