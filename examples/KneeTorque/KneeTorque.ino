// KneeTorque.ino - a microprocessor knee's 1 kHz loop on walkmech (Arduino or PlatformIO, any
// board with a float FPU; Cortex-M4F in the tests): read the knee angle, estimate its rate,
// and command the torque the 3R60's swing element and the All-Terrain knee would give there.
// The knee angle sensor is an analog potentiometer on A0 (0..1023 over 0..120 deg: set yours);
// the torque goes out as a number on Serial every 100 ms. The library is header-only: define
// WM_FLOAT for single precision on the target.
#define WM_FLOAT
#include <prosthesis.h>
#include <cmg.h>

static wm_knee_t r3r60, atk;
static wm_knee_state atk_state;
static wm_biquad_t rate_filter;     // the rate estimate's low-pass (cmg.h's biquad)
static wm_biquad_state rate_state; // zero: at rest
static float last_angle;
static unsigned long last_us, last_print;

static float knee_angle_rad(void)
{
    return (float)analogRead(A0) * (120.0f / 1023.0f) * WM_DEG;
}

void setup(void)
{
    Serial.begin(115200);
    r3r60 = wm_knee_default(WM_KNEE_3R60);
    atk = wm_knee_default(WM_KNEE_ATK);
    atk_state = wm_knee_state_init();
    wm_biquad_lowpass(50.0f, 1000.0f, &rate_filter); // 50 Hz on the 1 kHz rate estimate
    last_angle = knee_angle_rad();
    last_us = micros();
}

void loop(void)
{
    if (micros() - last_us < 1000UL) return; // the 1 kHz tick
    last_us += 1000UL;
    const float kappa = knee_angle_rad();
    const float rate = wm_biquad_step(&rate_filter, &rate_state, (kappa - last_angle) * 1000.0f);
    last_angle = kappa;
    // the torques in the knee-flexion sense (N m); tau_rest 0: the controller measures no load
    const float tau_3r60 = wm_knee_torque(&r3r60, NULL, kappa, rate, 0.0f).f;
    const float tau_atk = wm_knee_torque(&atk, &atk_state, kappa, rate, 0.0f).f;
    wm_knee_update(&atk, &atk_state, kappa, rate, 0.0f);
    if (millis() - last_print >= 100UL) {
        last_print = millis();
        Serial.print(kappa / WM_DEG);
        Serial.print(' ');
        Serial.print(tau_3r60);
        Serial.print(' ');
        Serial.println(tau_atk);
    }
}
