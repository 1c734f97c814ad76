#!/usr/bin/env python3
"""Write the three position tables of examples/ephemeris_apparition.toml (examples/ephemeris/).

They are SYNTHETIC: circular heliocentric orbits (the Earth at 1 AU in the ecliptic, the asteroid
at 1.4 AU inclined 8 deg), offset by a small, slowly moving Sun-barycentre vector so that the
Sun's table is not zero. They imitate the layouts of JPL Horizons VECTORS output that
`tumble simulate` reads (only the lines between $$SOE and $$EOE and the "Output units" line
matter; the header is for people):

  ephemeris/body.txt      text layout, VEC_TABLE = 3 (X Y Z line, then VX.. and LT.. lines), AU-D
  ephemeris/earth.txt     CSV layout (CSV_FORMAT = YES): JD, date, X, Y, Z, VX, VY, VZ,        AU-D
  ephemeris/sun.txt       text layout, VEC_TABLE = 1 (X Y Z line only), in km               (KM-S)

All are ecliptic J2000 positions relative to one origin (the barycentre), at 0.5-day steps of
JD (TDB) from 2461000.5 to 2461020.5. For a real apparition, ask Horizons for VECTORS tables of
the asteroid, the observer (e.g. Earth's geocentre, or your observatory code) and the Sun, all
with the same CENTER (e.g. '@0' or '@10'), REF_PLANE = ECLIPTIC, REF_SYSTEM = ICRF/J2000, and
OUT_UNITS AU-D or KM-S, and point [geometry.ephemeris] at them instead.

Standard library only:  python3 examples/make_ephemeris.py
"""

import datetime
import math
import os

AU_KM = 149_597_870.700
JD0, JD1, STEP = 2461000.5, 2461020.5, 0.5
N_EARTH = 2.0 * math.pi / 365.25636  # rad/day
A_BODY, INC, NODE = 1.4, math.radians(8.0), math.radians(40.0)
N_BODY = N_EARTH / A_BODY**1.5
# Longitudes at JD0: the asteroid a little ahead of opposition, so the phase angle changes.
LON_EARTH0 = math.radians(58.0)
U_BODY0 = math.radians(25.0)  # argument of latitude


def sun_offset(t):
    """The Sun relative to the barycentre, AU (a made-up slow drift)."""
    return [0.0031 + 2.0e-6 * t, -0.0042 + 1.5e-6 * t, 0.00012]


def earth(t):
    lon = LON_EARTH0 + N_EARTH * t
    s = sun_offset(t)
    return [s[0] + math.cos(lon), s[1] + math.sin(lon), s[2]]


def body(t):
    u = U_BODY0 + N_BODY * t
    x, y = A_BODY * math.cos(u), A_BODY * math.sin(u)
    # Incline by INC about the node line, then turn the node to NODE.
    y, z = y * math.cos(INC), y * math.sin(INC)
    x, y = x * math.cos(NODE) - y * math.sin(NODE), x * math.sin(NODE) + y * math.cos(NODE)
    s = sun_offset(t)
    return [s[0] + x, s[1] + y, s[2] + z]


def velocity(f, t, h=1e-3):
    a, b = f(t - h), f(t + h)
    return [(b[k] - a[k]) / (2 * h) for k in range(3)]


def calendar(jd):
    d = datetime.datetime(1970, 1, 1) + datetime.timedelta(days=jd - 2440587.5)
    return "A.D. " + d.strftime("%Y-%b-%d %H:%M:%S") + ".0000"


def header(target, units, layout):
    return (
        "*******************************************************************************\n"
        "SYNTHETIC table written by examples/make_ephemeris.py in the layout of a JPL Horizons\n"
        "VECTORS ephemeris; not real data.\n"
        f"Target body name: {target}\n"
        "Center body name: Solar System Barycenter (0)\n"
        "*******************************************************************************\n"
        f"Start time      : A.D. {calendar(JD0)[5:]} TDB\n"
        f"Stop  time      : A.D. {calendar(JD1)[5:]} TDB\n"
        "Step-size       : 720 minutes\n"
        "*******************************************************************************\n"
        "Reference frame : ICRF\n"
        "Coordinate systm: Ecliptic of J2000.0\n"
        f"Output units    : {units}\n"
        f"Output type     : GEOMETRIC cartesian states\n"
        f"Output format   : {layout}\n"
        "*******************************************************************************\n"
    )


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = os.path.join(here, "ephemeris")
    os.makedirs(out, exist_ok=True)
    n = int(round((JD1 - JD0) / STEP)) + 1
    epochs = [JD0 + k * STEP for k in range(n)]

    with open(os.path.join(out, "body.txt"), "w") as f:
        f.write(header("Synthetic asteroid", "AU-D", "3 (position, velocity, LT, range, range-rate)"))
        f.write("$$SOE\n")
        for jd in epochs:
            t = jd - JD0
            p, v = body(t), velocity(body, t)
            e = earth(t)
            rg = math.dist(p, e)
            f.write(f"{jd:.9f} = {calendar(jd)} TDB \n")
            f.write(" X ={:22.15E} Y ={:22.15E} Z ={:22.15E}\n".format(*p))
            f.write(" VX={:22.15E} VY={:22.15E} VZ={:22.15E}\n".format(*v))
            f.write(" LT={:22.15E} RG={:22.15E} RR={:22.15E}\n".format(rg * AU_KM / 299792.458 / 86400.0, rg, 0.0))
        f.write("$$EOE\n")

    with open(os.path.join(out, "earth.txt"), "w") as f:
        f.write(header("Earth (geocentre)", "AU-D", "2 (position and velocity), CSV"))
        f.write("            JDTDB,            Calendar Date (TDB),                      X,                      Y,                      Z,                     VX,                     VY,                     VZ,\n")
        f.write("**************************************************************************************************************************************************************************\n")
        f.write("$$SOE\n")
        for jd in epochs:
            t = jd - JD0
            p, v = earth(t), velocity(earth, t)
            f.write(f"{jd:.9f}, {calendar(jd)}, " + ", ".join(f"{c:22.15E}" for c in p + v) + ",\n")
        f.write("$$EOE\n")

    with open(os.path.join(out, "sun.txt"), "w") as f:
        f.write(header("Sun (10)", "KM-S", "1 (position only)"))
        f.write("$$SOE\n")
        for jd in epochs:
            p = [c * AU_KM for c in sun_offset(jd - JD0)]
            f.write(f"{jd:.9f} = {calendar(jd)} TDB \n")
            f.write(" X ={:22.15E} Y ={:22.15E} Z ={:22.15E}\n".format(*p))
        f.write("$$EOE\n")

    # The phase angle and distances over the span, for the README.
    for t in (0.5, 10.0, 18.5):
        b, e, s = body(t), earth(t), sun_offset(t)
        to_e = [e[k] - b[k] for k in range(3)]
        to_s = [s[k] - b[k] for k in range(3)]
        cosa = sum(to_e[k] * to_s[k] for k in range(3)) / (math.hypot(*to_e) * math.hypot(*to_s))
        print(f"JD {JD0 + t}: phase {math.degrees(math.acos(cosa)):.1f} deg, "
              f"r {math.hypot(*to_s):.3f} AU, Delta {math.hypot(*to_e):.3f} AU")
    print(f"wrote {out}/body.txt, earth.txt, sun.txt ({n} epochs each)")


if __name__ == "__main__":
    main()
