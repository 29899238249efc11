/* The Arduino API the KneeTorque sketch uses (analogRead, micros, millis, Serial), simulated, and
   a main that runs its setup() and loop() for two simulated seconds; the sketch is included as
   it ships (examples/KneeTorque/KneeTorque.ino). The knee follows 30 (1 - cos 2 pi t) deg,
   quantised as a 10-bit ADC over 120 deg. Built for the host and for the Cortex-M4F (run under
   QEMU) by make test; ends with "N passed, M failed". */
#include <math.h>
#include <stdio.h>

static unsigned long now_us;           /* the simulated clock: each micros() call moves it */
static unsigned long serial_lines;
static const int A0 = 0;

static unsigned long micros(void) { return now_us += 100UL; }
static unsigned long millis(void) { return now_us / 1000UL; }
static int analogRead(int pin)
{
    const double t = 1e-6 * (double)now_us, deg = 30.0 * (1.0 - cos(2.0 * 3.14159265358979 * t));
    (void)pin;
    return (int)(deg / 120.0 * 1023.0 + 0.5);
}
struct SerialPort {
    void begin(unsigned long baud) { (void)baud; }
    void print(float x) { (void)x; }
    void print(char c) { (void)c; }
    void println(float x) { (void)x; ++serial_lines; }
};
static SerialPort Serial;

#include "../../examples/KneeTorque/KneeTorque.ino"

int main(void)
{
    int pass = 0, fail = 0;
    unsigned long ticks = 0, prev = 0;
    setup();
    while (now_us < 2000000UL) {
        loop();
        if (last_us != prev) ++ticks; /* the sketch ran its 1 kHz body */
        prev = last_us;
    }
    /* 2000 ticks in two seconds, a line every 100 ms, and the sketch's knee gives the torque the
       library gives at the same angle and rate (its state aside) */
    if (ticks >= 1999 && ticks <= 2001) ++pass; else ++fail, printf("ticks %lu\n", ticks);
    if (serial_lines >= 19 && serial_lines <= 21) ++pass; else ++fail, printf("lines %lu\n", serial_lines);
    {
        const float k = 30.0f * WM_DEG, r = 1.0f;
        const float a = wm_knee_torque(&r3r60, NULL, k, r, 0.0f).f;
        const wm_r3r60_out o = wm_r3r60_knee(&r3r60.r3r60, k, r, 0.0f, 0.0f);
        if (isfinite(a) && fabsf(a - (o.tau_knee + wm_limit_torque(&r3r60.stop, k, r).f)) < 1e-4f) ++pass;
        else ++fail, printf("torque %g vs %g\n", (double)a, (double)o.tau_knee);
    }
    printf("%d passed, %d failed\n", pass, fail);
    return fail != 0;
}
