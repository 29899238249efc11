/* cmg.h - walkmech module: the control moment gyroscope of seed 004: flywheel inertia, reaction torque on the shank, gimbal feed-forward, walk and fall-prevention controllers, low-level PI and the trip detector (issue 6).

   Part of walkmech 0.1.0 (MIT license, see walkmech.h). Include walkmech.h's configuration
   macros (WM_FLOAT, WM_API, the math wrappers) before this file as for the core; this module
   includes walkmech.h itself and no other module.

   STATUS: this module's API is being built; until then it adds nothing to the core. */
#ifndef WM_CMG_H
#define WM_CMG_H

#include "walkmech.h"

#endif /* WM_CMG_H */
