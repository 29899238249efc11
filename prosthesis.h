/* prosthesis.h - walkmech module: knees and legs: the 3R60 hydraulic elements and knee, the All-Terrain knee's friction and extension assist, soft joint limits, a planar serial leg hanging from a prescribed hip with forward and inverse dynamics, motion profiles and gait metrics (issue 4).

   Part of walkmech 0.1.0 (MIT license, see walkmech.h). Include walkmech.h's configuration
   macros (WM_FLOAT, WM_API, the math wrappers) before this file as for the core; this module
   includes walkmech.h itself and no other module.

   STATUS: this module's API is being built; until then it adds nothing to the core. */
#ifndef WM_PROSTHESIS_H
#define WM_PROSTHESIS_H

#include "walkmech.h"

#endif /* WM_PROSTHESIS_H */
