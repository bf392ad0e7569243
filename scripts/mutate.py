#!/usr/bin/env python3
"""Plants one-token bugs in a scratch copy of the sources, one at a time, and runs the tests
on each: a mutant the suite does not fail is a test missing. Not run in CI (it takes about an
hour on 2 cores); the table it prints is docs/testing.md's.

    scripts/mutate.py [--scratch DIR] [--only 3,7]

The copy is HEAD's tracked files (git archive), built once in Release, then rebuilt
incrementally for each mutant, whose tests run in two stages (STAGES: the fast programs, then
the CLI ones only if those pass). A mutant counts as caught when a test fails (or times out);
the first failing tests are named. Each mutant must apply exactly once and compile.
"""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import time

# (what it breaks, file, the text, the bug). One token each, or as near as the language allows.
MUTANTS = [
    ("Hertz exponent 3/2 -> 1", "engine/contact_lanes_kernel.hpp",
     "static_cast<Real>(b.kn[l]) * c.delta * c.rootDelta;", "static_cast<Real>(b.kn[l]) * c.delta;"),
    ("effective mass m_i m_j / (m_i + m_j) -> m_i m_j / (2 m_j)", "engine/contact_law.cpp",
     "massI * massJ / (massI + massJ)", "massI * massJ / (massJ + massJ)"),
    ("effective radius R_i R_j / (R_i + R_j) -> R_i^2 / (R_i + R_j)", "engine/contact_law.cpp",
     "radiusI * radiusJ / (radiusI + radiusJ)", "radiusI * radiusI / (radiusI + radiusJ)"),
    ("Tsuji factor sqrt(m kn) -> sqrt(m kt)", "engine/contact_law.cpp",
     "settings.alpha * std::sqrt(c.effMass * c.kn)", "settings.alpha * std::sqrt(c.effMass * c.kt)"),
    ("Mindlin stiffness ratio 3/2 -> 1", "engine/contact_law.cpp",
     "c.kt = ratio * 1.5 * c.kn;", "c.kt = ratio * 1.0 * c.kn;"),
    ("Coulomb cap |Ft|^2 > (mu Fn)^2 -> |Ft|^2 > mu Fn", "engine/contact_lanes_kernel.hpp",
     "(ft2 > cap * cap)", "(ft2 > cap)"),
    ("pair torque sign (a contact's first particle)", "engine/particle_pass_kernel.hpp",
     "if constexpr (Rotation) rowTorque = rowTorque + r * loadPadded(as, push + 4);",
     "if constexpr (Rotation) rowTorque = rowTorque - r * loadPadded(as, push + 4);"),
    ("spring projection onto the tangent plane: minus -> plus", "engine/contact_lanes_kernel.hpp",
     "sx -= along * c.nx;", "sx += along * c.nx;"),
    ("damping work trapezoid (before + now) -> (before - now)", "engine/contact_lanes_kernel.hpp",
     "? half * (before + damping) * c.deltaDot * h", "? half * (before - damping) * c.deltaDot * h"),
    ("friction work: stored spring energy added instead of taken", "engine/contact_lanes_kernel.hpp",
     "-half * work * h - (springEnergy - storedBefore)", "-half * work * h + (springEnergy - storedBefore)"),
    ("ledger: primary damper work on (du - dx) -> (du + dx)", "engine/primary_state.cpp",
     "(s.damperForce + damper) * (du - dx)", "(s.damperForce + damper) * (du + dx)"),
    ("primary spring k (u - x) -> k (u + x)", "engine/primary_state.cpp",
     "primary.stiffness * (s.support - s.position)", "primary.stiffness * (s.support + s.position)"),
    ("neighbour skin test (skin/2)^2 -> (2 skin)^2", "engine/neighbor_list.hpp",
     "return 0.25 * skin_ * skin_;", "return 4.0 * skin_ * skin_;"),
    ("cell index: the last cell starts one early", "engine/neighbor_list.cpp",
     "cell < cells_[a] - 1 ?", "cell < cells_[a] - 2 ?"),
    ("wall normal of the low walls +1 instead of -1", "engine/contact_batch_kernel.hpp",
     "const double sign = high ? 1.0 : -1.0;", "const double sign = high ? 1.0 : 1.0;"),
    ("moving wall: particle velocity relative to the wall + instead of - (along x)",
     "engine/contact_batch_kernel.hpp",
     "double vx = v[i3] - ux,", "double vx = v[i3] + ux,"),
    ("wall contact point velocity: spin term sign (along x)", "engine/contact_batch_kernel.hpp",
     "vx += w[i3 + 1] * az - w[i3 + 2] * ay;", "vx -= w[i3 + 1] * az - w[i3 + 2] * ay;"),
    ("orientation turns by half the angle", "engine/world.cpp",
     "Eigen::AngleAxisd(2.0 * half, w / rate)", "Eigen::AngleAxisd(half, w / rate)"),
    ("steady state: stops before settings.blocks blocks", "engine/steady_state.cpp",
     "estimate.blocksUsed >= settings.blocks", "estimate.blocksUsed >= 1"),
    ("continuation: bed velocity shift sign", "engine/steady_state.cpp",
     "start.cavityVelocity - (state ? state->cavityVelocity : 0.0)",
     "start.cavityVelocity + (state ? state->cavityVelocity : 0.0)"),
    ("peak search: a maximum at the low end counted as bracketed", "study/peak_search.cpp",
     "result.bracketed = best != 0 && best + 1 != points.size();",
     "result.bracketed = best + 1 != points.size();"),
    ("loader default particle count 200 -> 199", "loader/case_schema.cpp",
     "constexpr int kDefaultCount = 200;", "constexpr int kDefaultCount = 199;"),
    ("study cache key without the steady-state settings", "study/point_keys.cpp",
     "{\"steady_state\", steadyStateJson(s)},", "{\"steady_state\", nullptr},"),
    ("checkpoint: the block in progress not restored", "engine/run_driver.cpp",
     "  if (measuring) current_ = block;", "  (void)measuring;"),
    ("velocity Verlet: the primary's half kick a full kick", "engine/world.cpp",
     "  kickPrimary(primary_, scene_.primary, half);\n  timer_", "  kickPrimary(primary_, scene_.primary, dt_);\n  timer_"),
    # Wrong force laws the energy balance alone cannot see (it books what was applied).
    ("primary damper force twice c", "engine/primary_state.cpp",
     "const double damper = primary.damping * (du / dt - s.velocity);",
     "const double damper = 2.0 * primary.damping * (du / dt - s.velocity);"),
    ("Tsuji normal damping twice eq. (8)", "engine/contact_law.cpp",
     "c.dampN = settings.alpha * std::sqrt(c.effMass * c.kn);",
     "c.dampN = 2.0 * settings.alpha * std::sqrt(c.effMass * c.kn);"),
    ("wall work: the walls' force of the step before left out of the trapezoid", "engine/primary_state.cpp",
     "ledger.wallWork += 0.5 * (s.wallForceX + wallForceX)",
     "ledger.wallWork += 0.5 * (wallForceX + wallForceX)"),
    # The stopping rule's and the estimators' thresholds, each loosened (issue 31).
    ("MSER: the warm-up over wherever the minimum lies (cap n/2 dropped)", "engine/statistics/output_analysis.cpp",
     "best < n / 2};", "best <= n};"),
    ("lag-1 test of the batch means at twice its bound", "engine/statistics/output_analysis.cpp",
     "r1 <= normalQuantile(0.95) / std::sqrt", "r1 <= 2.0 * normalQuantile(0.95) / std::sqrt"),
    ("drift bound two half-widths -> four", "engine/statistics/output_analysis.cpp",
     "std::abs(out.drift) <= 2.0 * out.halfWidth();", "std::abs(out.drift) <= 4.0 * out.halfWidth();"),
    ("a drift below twice the precision taken as settled", "engine/steady_state.cpp",
     "std::abs(estimate.relativeDrift) <= settings.precision;",
     "std::abs(estimate.relativeDrift) <= 2.0 * settings.precision;"),
    ("batch means stop at 1.5 times the precision", "engine/steady_state.cpp",
     "estimate.rms.relativeHalfWidth() <= settings.precision;",
     "estimate.rms.relativeHalfWidth() <= 1.5 * settings.precision;"),
    ("the band stops at 1.5 times the precision", "engine/steady_state.cpp",
     "band.rms.relativeHalfWidth() <= settings.precision;",
     "band.rms.relativeHalfWidth() <= 1.5 * settings.precision;"),
    ("batch means' variance not inflated for the correlation left", "engine/statistics/output_analysis.cpp",
     "(1.0 + residual) / (1.0 - residual)", "1.0"),
    # The statistics module's combinations of intervals, each loosened (issue 31).
    ("pooled starts: the interval not widened to hold every start's value", "engine/statistics/interval.cpp",
     "    pooled.low = std::min(pooled.low, m.value);\n    pooled.high = std::max(pooled.high, m.value);\n", ""),
    ("pooled starts: touching intervals taken for two states", "engine/statistics/interval.cpp",
     "highestLow > lowestHigh;", "highestLow >= lowestHigh;"),
    ("pooled starts: Welch's degrees of freedom one more", "engine/statistics/interval.cpp",
     "std::floor(variance * variance / dofDenominator + 1e-9))",
     "std::floor(variance * variance / dofDenominator + 1e-9) + 1.0)"),
    ("a standard error at the normal's quantile whatever its dof", "engine/statistics/interval.cpp",
     "x.halfWidth() / twoSidedQuantile(x.confidence, x.dof)", "x.halfWidth() / twoSidedQuantile(x.confidence, INFINITY)"),
    ("a maximum's hull from the smallest low end", "engine/statistics/interval.cpp",
     "if (!lowEnd || e.low > lowEnd->low) lowEnd = &e;", "if (!lowEnd || e.low < lowEnd->low) lowEnd = &e;"),
    ("a band's r.m.s.: one point's error for all of them", "engine/statistics/interval.cpp",
     "    variance += term;", "    variance = term;"),
    ("Figure 6's frames a period truncated, not rounded", "report/claims.cpp",
     "std::round(perPeriodExact)", "std::floor(perPeriodExact)"),
    ("vertical drive: the held bed weight's preload with the wrong sign", "engine/world.cpp",
     "load_.preload -= particles_.mass[i] * scene_.gravity.x();",
     "load_.preload += particles_.mass[i] * scene_.gravity.x();"),
    ("force drive: the force's work trapezoid (before + now) -> (before - now)",
     "engine/primary_state.cpp",
     "0.5 * (s.drivingForce + drivingForce) * dx", "0.5 * (s.drivingForce - drivingForce) * dx"),
    ("vertical drive: the preload's potential -P x -> +P x", "engine/primary_state.cpp",
     "      s.preload * s.position;", "      -s.preload * s.position;"),
    ("free decay: the log decrement's 4 pi^2 -> 2 pi^2", "engine/statistics/decay_analysis.cpp",
     "std::sqrt(4.0 * std::numbers::pi * std::numbers::pi + delta * delta)",
     "std::sqrt(2.0 * std::numbers::pi * std::numbers::pi + delta * delta)"),
    ("random drive: a bin's coefficient N(0, level df) -> N(0, 2 level df)",
     "engine/random_signal.cpp",
     "std::sqrt(band.level / period);", "std::sqrt(2.0 * band.level / period);"),
    ("Welch: the one-sided density's doubling left out", "engine/statistics/spectral.cpp",
     "return unpaired ? scale_ : 2.0 * scale_;", "return unpaired ? scale_ : scale_;"),
    ("vertical drive: gravity turned up the moving axis", "engine/drive_frame.cpp",
     "s.gravity = Vec3(user.gravity.y(), -user.gravity.x(), user.gravity.z());",
     "s.gravity = Vec3(-user.gravity.y(), -user.gravity.x(), user.gravity.z());"),
    ("force drive: the force's value a step late (at t - dt)", "engine/world.cpp",
     "applyWallForce(primary_, scene_.primary, signal_, driveTime(), context.wallForceX,",
     "applyWallForce(primary_, scene_.primary, signal_, driveTime() - dt_, context.wallForceX,"),
    ("characterization: m_eff's sign", "engine/statistics/bed_force.cpp",
     "b.effectiveMass = sinPart / (amplitude * w * w);",
     "b.effectiveMass = -sinPart / (amplitude * w * w);"),
    ("characterization: c_eff's sign", "engine/statistics/bed_force.cpp",
     "b.effectiveDamping = -cosPart / (amplitude * w);",
     "b.effectiveDamping = cosPart / (amplitude * w);"),
    ("characterization: the in-phase sum against cos instead of sin", "engine/run_driver.cpp",
     "f.sinSum += force * std::sin(phase);", "f.sinSum += force * std::cos(phase);"),
    ("characterization: starts' c_eff pooled from their m_eff", "study/point_outcome.cpp",
     "pooled.effectiveDamping = pool(&DamperResponse::effectiveDamping);",
     "pooled.effectiveDamping = pool(&DamperResponse::effectiveMass);"),
    ("prediction: the dashpot's impedance -i w c -> +i w c", "study/prediction.cpp",
     "const std::complex<double> z(d.mass * w * w, -w * d.damping);",
     "const std::complex<double> z(d.mass * w * w, w * d.damping);"),
    ("prediction: the map's weights in log Gamma reversed", "study/prediction.cpp",
     "std::log(gamma / a.acceleration) / std::log(b.acceleration / a.acceleration);",
     "std::log(b.acceleration / gamma) / std::log(b.acceleration / a.acceleration);"),
    ("modes: the base drive's modal force by the shape, not the participation",
     "engine/primary_state.cpp",
     "m.stiffness * (m.participation * s.support - s.modePosition[i]) + damper;",
     "m.stiffness * (m.shape * s.support - s.modePosition[i]) + damper;"),
    ("modes: the bed's force on a mode without its shape", "engine/primary_state.cpp",
     "                     m.shape * (s.preload - s.wallForceX);",
     "                     (s.preload - s.wallForceX);"),
    ("refined peak: a failed grid point ends the curve's grid, not only its refinement",
     "study/study_runner.cpp",
     "const bool onGrid = curveOfResponse && calls < static_cast<int>(coarse.size());",
     "const bool onGrid = false;"),
    ("findings: a tie of intervals counted as a contradiction", "report/claim_judging.cpp",
     "if (a.low > b.high) return Tri::No;", "if (a.low >= b.high) return Tri::No;"),
    ("findings: a curve's settings without the base case's", "report/curve_series.cpp",
     "if (baseCase.is_object()) addDottedLeaves(baseCase, \"\", settings);", ""),
    ("warnings: a preview study warns at the run's energy-balance limit",
     "report/study_report.cpp",
     "if (plan.energyBalanceLimit) facts.energyBalanceLimit = *plan.energyBalanceLimit;", ""),
    ("page: Table 1's stiffness the paper's choice whatever the wall's", "report/reproduction_page.cpp",
     "contact.value(\"stiffness_wall\", json()) == kTable1WallStiffness;", "true;"),
]

# The fast programs first: most bugs fail them, and the slower CLI tests only run on the rest.
STAGES = ["unit|verification|stability", "cli|study|render"]


def run(command, cwd, timeout=None, log=None):
    with open(log, "w") if log else open(os.devnull, "w") as out:
        return subprocess.run(command, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                              timeout=timeout).returncode


def failed_tests(build):
    failed = pathlib.Path(build, "Testing", "Temporary", "LastTestsFailed.log")
    if not failed.exists():
        return []
    return [line.split(":", 1)[1].strip() for line in failed.read_text().splitlines() if ":" in line]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scratch", default="/tmp/granudamp-mutants")
    parser.add_argument("--only", default="", help="mutant numbers, e.g. 3,7")
    args = parser.parse_args()
    root = pathlib.Path(__file__).resolve().parent.parent
    scratch = pathlib.Path(args.scratch)
    source, build = scratch / "src", scratch / "build"
    if source.exists():
        shutil.rmtree(source)
    source.mkdir(parents=True)
    archive = subprocess.run(["git", "archive", "HEAD"], cwd=root, check=True, capture_output=True)
    subprocess.run(["tar", "-x", "-C", str(source)], input=archive.stdout, check=True)
    configure = ["cmake", "-S", str(source), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                 "-DGRANUDAMP_BUILD_BENCHMARKS=OFF", "-DGRANUDAMP_PYTHON=OFF"]
    if shutil.which("ninja"):
        configure += ["-G", "Ninja"]
    if shutil.which("ccache"):
        configure += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
    subprocess.run(configure, check=True, stdout=subprocess.DEVNULL)
    scratch.mkdir(exist_ok=True)
    jobs = str(os.cpu_count() or 2)
    if run(["cmake", "--build", str(build), "-j", jobs], source, log=scratch / "build.log") != 0:
        sys.exit(f"the unmutated copy does not build: {scratch / 'build.log'}")
    only = {int(n) for n in args.only.split(",") if n}
    rows, caught = [], 0
    for number, (what, file, text, bug) in enumerate(MUTANTS, start=1):
        if only and number not in only:
            continue
        path = source / file
        original = path.read_text()
        if original.count(text) != 1:
            sys.exit(f"mutant {number} ({what}): '{text}' is in {file} {original.count(text)} times")
        path.write_text(original.replace(text, bug))
        begin = time.time()
        try:
            if run(["cmake", "--build", str(build), "-j", jobs], source,
                   log=scratch / f"build-{number}.log") != 0:
                sys.exit(f"mutant {number} ({what}) does not compile: {scratch / f'build-{number}.log'}")
            status, tests = 0, []
            for stage, labels in enumerate(STAGES):
                status = run(["ctest", "-L", labels, "-j", jobs, "--stop-on-failure",
                              "--timeout", "600"], build, log=scratch / f"ctest-{number}-{stage}.log")
                if status != 0:
                    tests = failed_tests(build)
                    break
        finally:
            path.write_text(original)
        caught += status != 0
        verdict = ("caught by " + ", ".join(tests[:3]) + (" ..." if len(tests) > 3 else "")
                   if status != 0 else "NOT CAUGHT")
        rows.append(f"| {number} | {what} (`{file}`) | {verdict} |")
        print(f"{number:2d}. {what}: {verdict} ({time.time() - begin:.0f} s)", flush=True)
    # The unmutated sources again, so that the scratch build is left as HEAD built it.
    run(["cmake", "--build", str(build), "-j", jobs], source)
    print(f"\n{caught} of {len(rows)} caught (labels {', then '.join(STAGES)})\n")
    print("| # | bug | result |\n|---|---|---|")
    print("\n".join(rows))
    return 0 if caught == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
