#!/usr/bin/env python3
"""The first bending modes of a uniform cantilever (Euler-Bernoulli, clamped at x = 0) as
granudamp's primary.modes: each mode normalized to 1 at the tip, its modal mass, stiffness,
damping, the shape at the cavity and the base drive's participation (docs/structures.md).
Plain Python (no numpy): the integrals by Simpson's rule.

  scripts/cantilever_modes.py            the table of docs/structures.md and the modes' JSON
"""
import json
import math

E = 206e9          # Pa, steel
RHO = 7900.0       # kg/m^3
B, H = 0.030, 0.005  # m, width and thickness
L = 0.61           # m: f1 about 11 Hz, in Table 1's damper range (9-14 Hz)
CAVITY_AT = 0.95   # x / L of the cavity
ZETA = 0.005       # damping ratio of every mode
# beta_n L and sigma_n of the clamped-free beam's characteristic equation cos cosh = -1.
ROOTS = [(1.87510407, 0.734095514), (4.69409113, 1.018467319)]


def shape(beta, sigma, x):
    bx = beta * x
    return math.cosh(bx) - math.cos(bx) - sigma * (math.sinh(bx) - math.sin(bx))


def simpson(f, a, b, n=4000):
    h = (b - a) / n
    total = f(a) + f(b)
    for k in range(1, n):
        total += (4 if k % 2 else 2) * f(a + k * h)
    return total * h / 3.0


def modes():
    area = B * H
    inertia = B * H ** 3 / 12.0
    line_mass = RHO * area
    out = []
    for beta_l, sigma in ROOTS:
        beta = beta_l / L
        tip = shape(beta, sigma, L)
        phi = lambda x: shape(beta, sigma, x) / tip  # 1 at the tip
        mass = line_mass * simpson(lambda x: phi(x) ** 2, 0.0, L)
        omega = beta_l ** 2 * math.sqrt(E * inertia / (line_mass * L ** 4))
        stiffness = mass * omega ** 2
        out.append({
            "frequency": omega / (2.0 * math.pi),
            "mass": mass,
            "stiffness": stiffness,
            "damping": 2.0 * ZETA * math.sqrt(stiffness * mass),
            "shape": phi(CAVITY_AT * L),
            "participation": line_mass * simpson(phi, 0.0, L) / mass,
        })
    return out


def main():
    ms = modes()
    print(f"beam: L = {L} m, {B * 1e3:g} x {H * 1e3:g} mm, rho A L = {RHO * B * H * L:.6g} kg,"
          f" rho A L / 4 = {RHO * B * H * L / 4:.6g} kg")
    print("| mode | f (Hz) | mass (kg) | stiffness (N/m) | damping (N s/m) | shape at 0.95 L "
          "| participation |")
    print("|---|---|---|---|---|---|---|")
    for n, m in enumerate(ms, 1):
        print(f"| {n} | {m['frequency']:.4f} | {m['mass']:.6g} | {m['stiffness']:.6g} "
              f"| {m['damping']:.6g} | {m['shape']:.6f} | {m['participation']:.6f} |")
    rigid = 1.0 - sum(m["shape"] * m["participation"] for m in ms)
    print(f"rigid share 1 - sum phi p = {rigid:.6f}")
    keys = ("mass", "stiffness", "damping_ratio", "shape", "participation")
    print(json.dumps([{k: (ZETA if k == "damping_ratio" else float(f"{m[k]:.6g}")) for k in keys}
                      for m in ms]))


if __name__ == "__main__":
    main()
