/* view.h - the examples' view CSV: what examples/view/view.py needs to draw a whole-body run
   (a page you can play, a filmstrip). "# key: value" headers name the points, the segments
   between them, the prosthetic and trunk points, the forces and where they act, the joint
   angles; a row per frame gives t, each point's x and z (m), each force's x and z (N), each
   angle (deg). Headers may follow the rows (the gait events, known at the end). The README's
   "Viewing a run" documents the format. */
#ifndef WALKMECH_EXAMPLES_VIEW_H
#define WALKMECH_EXAMPLES_VIEW_H

#include <stdio.h>

#include "../bodies.h"

/* The biped's (and the walker's) figure: the HAT's top, the hips, each leg's knee, ankle,
   heel and ball (the first and last contact points), each foot's ground force at its centre
   of pressure; the joint angles of wm_biped_out.joint. side "R" or "L" is prosthetic (NULL:
   none); cmg nonzero draws the CMG at the prosthetic shank's centre of mass. */
static inline void view_biped_header(FILE *f, const char *title, const wm_biped_t *body,
                                     const char *prosthetic_side, int cmg)
{
    const char *p = prosthetic_side;
    if (!f) return;
    fprintf(f, "# walkmech view\n# title: %s\n", title);
    fprintf(f, "# points: top hip knee_R ankle_R heel_R ball_R knee_L ankle_L heel_L ball_L\n");
    fprintf(f, "# segments: hip-top hip-knee_R knee_R-ankle_R ankle_R-heel_R heel_R-ball_R ball_R-ankle_R "
               "hip-knee_L knee_L-ankle_L ankle_L-heel_L heel_L-ball_L ball_L-ankle_L\n");
    fprintf(f, "# trunk: top\n# centre: hip\n");
    fprintf(f, "# weight: %.3f\n", (double)(body->gravity * (body->hat.mass + body->thigh[0].mass +
                                                            body->thigh[1].mass + body->shank[0].mass +
                                                            body->shank[1].mass + body->foot[0].mass +
                                                            body->foot[1].mass)));
    if (p) fprintf(f, "# prosthetic_side: %s\n# prosthetic: knee_%s ankle_%s heel_%s ball_%s\n", p, p, p, p, p);
    if (cmg) fprintf(f, "# cmg: cmg\n");
    fprintf(f, "# forces: R@cop_R L@cop_L\n# joints: hip_R knee_R ankle_R hip_L knee_L ankle_L\n");
    fprintf(f, "t,top_x,top_z,hip_x,hip_z,knee_R_x,knee_R_z,ankle_R_x,ankle_R_z,heel_R_x,heel_R_z,"
               "ball_R_x,ball_R_z,knee_L_x,knee_L_z,ankle_L_x,ankle_L_z,heel_L_x,heel_L_z,ball_L_x,"
               "ball_L_z,cop_R_x,cop_R_z,cop_L_x,cop_L_z,cmg_x,cmg_z,FR_x,FR_z,FL_x,FL_z,"
               "hip_R,knee_R,ankle_R,hip_L,knee_L,ankle_L\n");
}

/* One frame from the evaluation's kinematics (wm_biped_work.kin) and outputs. */
static inline void view_biped_row(FILE *f, double t, const wm_mb_frame *kin, const wm_biped_t *body,
                                  const wm_biped_out *o)
{
    wm_vec2 p[12];
    int i;
    if (!f) return;
    p[0] = wm_mb_point(kin, 0, body->hat.distal, NULL);
    p[1] = kin[0].o;
    for (i = 0; i < 2; ++i) {
        p[2 + 4 * i] = kin[3 * i + 2].o;
        p[3 + 4 * i] = kin[3 * i + 3].o;
        p[4 + 4 * i] = wm_mb_point(kin, 3 * i + 3, body->contact[0], NULL);
        p[5 + 4 * i] = wm_mb_point(kin, 3 * i + 3, body->contact[body->n_contacts - 1], NULL);
    }
    p[10] = wm_mb_point(kin, 2, body->shank[0].com, NULL); /* the prosthetic shank's centre */
    fprintf(f, "%.4f", t);
    for (i = 0; i < 10; ++i) fprintf(f, ",%.4f,%.4f", (double)p[i].x, (double)p[i].z);
    for (i = 0; i < 2; ++i) fprintf(f, ",%.4f,0", (double)o->cop_x[i]);
    fprintf(f, ",%.4f,%.4f", (double)p[10].x, (double)p[10].z);
    for (i = 0; i < 2; ++i) fprintf(f, ",%.2f,%.2f", (double)o->grf[i].x, (double)o->grf[i].z);
    for (i = 0; i < 6; ++i) fprintf(f, ",%.3f", (double)(o->joint[i] / WM_DEG));
    fprintf(f, "\n");
}

/* A gait event line: "# events: touchdown R 0.512 1.634 ...". */
static inline void view_events(FILE *f, const char *kind, const char *side, const wm_real *t, int n)
{
    int i;
    if (!f) return;
    fprintf(f, "# events: %s %s", kind, side);
    for (i = 0; i < n; ++i) fprintf(f, " %.4f", (double)t[i]);
    fprintf(f, "\n");
}

#endif
