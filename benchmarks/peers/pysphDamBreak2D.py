"""PySPH's 2-D dam break (pysph.examples.dam_break_2d, WCSPH) at a chosen dx,
for the side-by-side benchmark: the surge front against Martin & Moyce (1952)
with the metric of sphFoam's `postProcess -func damBreakFront` (SurgeFront.C).

  /usr/bin/python3 pysphDamBreak2D.py --dx 0.03 --reference martinMoyce1952.csv \
      --out DIR [--front-out front.csv] [PySPH options, e.g. --openmp]

The example fixes the particle mass and h at its module default dx (0.03 m);
here both follow --dx, so that a finer run is a finer run. Output every
~0.016 s (--pfreq) to t = 0.7 s (T = 3.16 with a = 1 m). Prints one line:
  pysph dx D particles N steps S wall W rawRms R shiftedRms E shift DT
(wall: seconds of the solver loop, excluding PySPH's code generation).
"""
import argparse
import math
import os
import sys
import time

import numpy as np


def read_front_csv(path):
    pts = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s[0] == '#' or s[0].isalpha():
                continue
            t, z = s.split(',')
            pts.append((float(t), float(z)))
    return pts


def interpolate(sim, T):
    ts = [p[0] for p in sim]
    if not sim or T < ts[0] or T > ts[-1]:
        return math.nan
    return float(np.interp(T, ts, [p[1] for p in sim]))


def rms(sim, ref, shift):
    s2 = 0.0
    for T, Z in ref:
        z = interpolate(sim, T + shift)
        if math.isnan(z):
            return math.nan
        s2 += (z - Z) ** 2
    return math.sqrt(s2 / len(ref))


def surge_front_error(sim, reference, Tmin=0.8, Tmax=3.0, max_shift=0.6):
    """The metric of SurgeFront.C: raw RMS of Z at the reference points in
    [Tmin, Tmax], and the smallest RMS over shifts of the simulated time on a
    1e-3 grid within +-max_shift."""
    ref = [p for p in reference if Tmin <= p[0] <= Tmax]
    raw = rms(sim, ref, 0.0)
    best, best_shift = raw, 0.0
    steps = int(round(max_shift / 1e-3))
    for k in range(-steps, steps + 1):
        r = rms(sim, ref, k * 1e-3)
        if not math.isnan(r) and r < best:
            best, best_shift = r, k * 1e-3
    return raw, best, best_shift, len(ref)


def main():
    ours = argparse.ArgumentParser(add_help=False)
    ours.add_argument('--reference', required=True)
    ours.add_argument('--front-out', default=None)
    ours.add_argument('--check-front', default=None,
                      help='only apply the metric to a "T,Z" file (a cross-check against postProcess)')
    args, rest = ours.parse_known_args()
    reference = read_front_csv(args.reference)
    if args.check_front:
        raw, shifted, shift, n = surge_front_error(read_front_csv(args.check_front), reference)
        print('metric rawRms %.8g shiftedRms %.8g shift %.4g points %d' % (raw, shifted, shift, n))
        return

    from pysph.examples import dam_break_2d as db
    from pysph.base.utils import get_particle_array

    class DamBreak(db.DamBreak2D):
        def create_particles(self):
            fluid, boundary = super().create_particles()
            m = self.dx ** 2 * db.ro
            for pa in (fluid, boundary):
                pa.m[:] = m
                pa.h[:] = self.h
            return [fluid, boundary]

    # --tf and --pfreq on the command line: setting tf or output_at_times
    # through configure_solver makes PySPH 1.0b1's run diverge (seen at dx 0.03).
    dx = 0.03
    if '--dx' in rest:
        dx = float(rest[rest.index('--dx') + 1])
    pfreq = max(1, int(round(200 * 0.03 / dx)))   # ~45 snapshots to t = 0.7 s
    sys.argv = [sys.argv[0], '--tf', '0.7', '--pfreq', str(pfreq)] + rest
    app = DamBreak(fname='dam_break_2d')
    t0 = time.time()
    app.run()
    wall = time.time() - t0

    from pysph.solver.utils import iter_output, get_files
    files = get_files(app.output_dir, 'dam_break_2d')
    fronts = []
    xwall = None
    a = None
    for sd, fluid in iter_output(files, 'fluid'):
        fronts.append((sd['t'], float(fluid.get('x').max())))
    # The wall the column leans on: the innermost left-wall layer (boundary
    # particles left of the fluid, above the bed layers).
    from pysph.solver.utils import load
    data = load(files[0])
    xb, yb = data['arrays']['boundary'].get('x'), data['arrays']['boundary'].get('y')
    xf = data['arrays']['fluid'].get('x')
    mask = (xb < xf.min()) & (yb > 0.5)
    xwall = float(xb[mask].max())
    dx = app.dx
    a = fronts[0][1] - xwall + 0.5 * dx   # as postProcess: initial front + dx/2 from the wall
    # The wall particles' centres are the wall face in sphFoam; in PySPH the
    # fluid starts one dx from the innermost layer: the face is dx/2 in front of it.
    xface = xwall + 0.5 * dx
    a = fronts[0][1] - xface + 0.5 * dx
    g = 9.81
    scale = math.sqrt(2 * g / a)
    sim = [(t * scale, (x - xface) / a) for t, x in fronts]
    if args.front_out:
        with open(args.front_out, 'w') as f:
            f.write('# PySPH dam_break_2d, dx %g, a %g m\nT,Z\n' % (dx, a))
            for T, Z in sim:
                f.write('%.8g,%.8g\n' % (T, Z))
    raw, shifted, shift, n = surge_front_error(sim, reference)
    nfluid = len(xf)
    steps = app.solver.count
    print('pysph dx %g particles %d steps %d wall %.3f rawRms %.6g shiftedRms %.6g shift %.4g a %.6g'
          % (dx, nfluid + len(xb), steps, wall, raw, shifted, shift, a))


if __name__ == '__main__':
    main()
