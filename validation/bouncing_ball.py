"""The completely inelastic bouncing ball on a sinusoidally vibrating plate (IBBM), the
reference model of particle dampers on a shaker (Masmoudi et al., Granular Matter 18 (2016) 71;
Ferreyra, Baldini, Pugnaloni and Job 2020).

A ball of mass m on a plate at z_p = A sin(phi), phi = w t, Gamma = A w^2 / g. Riding on the
plate it takes off where the plate decelerates at g (the plate pulls away from it), flies
ballistically, and lands without rebound (e = 0): it then rides again, or takes off at once
if the plate is still decelerating faster than g there. The force the plate exerts on it is
m (a_p + g) while it rides, nothing in flight, and the impulse m (v_p - v_ball) at a landing.

apparent_mass(gamma) gives M*/m = i F_1 / (m A w^2) over many cycles after a transient (the
convention of sim/shaker.hpp: M' is the real part, M'' > 0 takes energy from the drive), the
loss factor M''/m and the share of time in flight. Lengths are in A, velocities in A w, times
in 1/w, so the model depends on Gamma alone.
"""

import math


def _landing(phi0, z0, v0, gamma, step=1e-3):
    """First phase after phi0 where the ball (height z0, velocity v0 at phi0) meets the plate."""

    def gap(phi):
        tau = phi - phi0
        return z0 + v0 * tau - tau * tau / (2.0 * gamma) - math.sin(phi)

    lo = phi0 + 1e-9
    hi = lo
    while gap(hi + step) > 0.0:
        hi += step
        if hi - phi0 > 200.0:
            raise RuntimeError("no landing")
    lo, hi = hi, hi + step
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if gap(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _next_takeoff(phi, gamma):
    """The first phase >= phi where the plate decelerates at g or more, sin(phi) >= 1/gamma."""
    if math.sin(phi) >= 1.0 / gamma:
        return phi
    candidate = math.asin(1.0 / gamma)
    candidate += 2.0 * math.pi * math.floor((phi - candidate) / (2.0 * math.pi))
    while candidate < phi:
        candidate += 2.0 * math.pi
    return candidate


def apparent_mass(gamma, cycles=400, transient=100, ride_points=64):
    """(M'/m, M''/m, flight fraction) of the inelastic bouncing ball at Gamma."""
    if gamma <= 1.0:
        return 1.0, 0.0, 0.0
    f1 = 0j
    flight_time = 0.0
    start, end = 2.0 * math.pi * transient, 2.0 * math.pi * (transient + cycles)

    def ride(a, b):
        # (1/pi) int (1/gamma - sin phi) e^{i phi} dphi over the part of [a, b] in the window.
        a, b = max(a, start), min(b, end)
        if b <= a:
            return 0j
        n = max(2, int(ride_points * (b - a) / (2 * math.pi)) * 2)
        h = (b - a) / n
        total = 0j
        for k in range(n + 1):
            phi = a + k * h
            w = 1.0 if k in (0, n) else (4.0 if k % 2 else 2.0)
            total += w * (1.0 / gamma - math.sin(phi)) * complex(math.cos(phi), math.sin(phi))
        return total * h / 3.0 / math.pi

    phi = 0.0
    while phi < end:
        takeoff = _next_takeoff(phi, gamma)
        f1 += ride(phi, takeoff)
        landing = _landing(takeoff, math.sin(takeoff), math.cos(takeoff), gamma)
        if landing > start:
            flight_time += min(landing, end) - max(takeoff, start)
        if start <= landing < end:
            v_ball = math.cos(takeoff) - (landing - takeoff) / gamma
            f1 += (math.cos(landing) - v_ball) * complex(math.cos(landing), math.sin(landing)) / math.pi
        phi = landing
    f1 /= cycles
    m = 1j * f1
    return m.real, m.imag, flight_time / (end - start)


if __name__ == "__main__":
    for g in (0.5, 1.5, 2.5, 3.0, 4.0, 5.0, 8.0, 12.0):
        mr, mi, fl = apparent_mass(g)
        print(f"Gamma {g:5.2f}: M'/m {mr:8.4f}  M''/m {mi:8.4f}  flight {fl:6.3f}")
