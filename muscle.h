/* muscle.h - walkmech module: the Geyer Hill-type muscle-tendon unit, activation dynamics, moment arms and MTU length, the Umberger metabolic rate and the muscle tables of seed 004 Appendix C (issue 3).

   Part of walkmech 0.1.0 (MIT license, see walkmech.h). Include walkmech.h's configuration
   macros (WM_FLOAT, WM_API, the math wrappers) before this file as for the core; this module
   includes walkmech.h itself and no other module.

   STATUS: this module's API is being built; until then it adds nothing to the core. */
#ifndef WM_MUSCLE_H
#define WM_MUSCLE_H

#include "walkmech.h"

#endif /* WM_MUSCLE_H */
