#!/usr/bin/env python3
"""Writes presets/scenarios/*.json: one scenario per result the thesis reports (GUIDE table).
The files are data; this script only saves typing and keeps their names consistent.
Run from the project root: python3 scripts/make_presets.py"""
import json, math, os

OUT = "presets/scenarios"
os.makedirs(OUT, exist_ok=True)
FS_PATH = [[0, 0], [30, 12], [60, 0], [90, 8], [120, 25], [105, 70], [70, 50], [40, 80]]
B1_PATH = [[0, 0], [30, 8], [60, 0], [90, 8], [120, 25], [105, 100], [70, 150], [40, 175]]
LANE = [[0, 0], [30, 8], [60, 4], [80, 4], [120, 4], [170, 20], [200, 0], [300, 50]]
CAR201_PATH = [[0, 0], [30, 8], [60, 0], [90, 12], [120, 25], [105, 70], [70, 50], [40, 80]]
SLALOM = [[0, 0], [30, 10], [60, 3], [90, 10], [120, 3], [150, 10]]
B2_PATH = [[0, 0], [30, 15], [60, 0], [90, 8], [120, 25], [105, 120], [70, 150], [40, 120]]


def length(p):
    return sum(math.dist(a, b) for a, b in zip(p, p[1:]))


def path_duration(p, kmh):
    return round(max(30.0, 2.0 * length(p) / (kmh / 3.6)), 0)


def save(slug, scen):
    with open(os.path.join(OUT, slug + ".json"), "w") as f:
        json.dump(scen, f, indent=2)
        f.write("\n")


def kmh_slug(v):
    return (f"{v:g}").replace(".", "p") + "kmh"


# open loop
save("carsimed-constant-steer-40kmh", dict(
    name="CarSimEd validation: 1700 kg car, 3 deg constant steer, 40 km/h (Figs 4.8-4.20)",
    notes="Thesis ch. 4.5, Table 4.6 car, 4DOF, 4 s. The thesis gives figures only (no numbers).",
    model="4dof", speed_kmh=40, duration_s=4, vehicle="carsimed-1700",
    manoeuvre=dict(kind="constant_steer", steer_deg=3)))
save("carsimed-constant-steer-50kmh", dict(
    name="CarSimEd validation: 1700 kg car, 3 deg constant steer, 50 km/h (Fig 4.16)",
    model="4dof", speed_kmh=50, duration_s=4, vehicle="carsimed-1700",
    manoeuvre=dict(kind="constant_steer", steer_deg=3)))
save("carsimed-sine-steer-40kmh", dict(
    name="CarSimEd validation: 1700 kg car, 3 deg sine steer, 3 s period, 40 km/h",
    notes="Continuous sine for the whole run (GUIDE); 2 cycles.",
    model="4dof", speed_kmh=40, duration_s=6, vehicle="carsimed-1700",
    manoeuvre=dict(kind="sine_steer", amplitude_deg=3, period_s=3)))
save("b3-handsim-50kmh-3deg", dict(
    name="HANDSIM paper (B3): 1200 kg car, 3 deg constant steer, 50 km/h, 10 s",
    model="4dof", speed_kmh=50, duration_s=10, vehicle="passenger-1200-b1",
    manoeuvre=dict(kind="constant_steer", steer_deg=3)))
save("handsim-default-constant-steer", dict(
    name="HANDSIM Data Entry default car: 2 deg constant steer, 40 km/h, 2DOF",
    model="2dof", speed_kmh=40, duration_s=5, vehicle="handsim-default",
    manoeuvre=dict(kind="constant_steer", steer_deg=2)))
save("understeer-ramp-steer-fs", dict(
    name="Lesson: slowly increasing steer (ISO 4138-like) on the Table 5.1 car, 40 km/h",
    model="2dof", speed_kmh=40, duration_s=10, vehicle="fs-table-5-1",
    manoeuvre=dict(kind="ramp_steer", rate_deg_per_s=0.5, max_deg=5)))
for slug, veh, aux in [("car-201-constant-steer-43kmh-no-aux", "car-201", 0),
                       ("car-201-constant-steer-43kmh-aux-2250", "car-201", 2250),
                       ("car-201-constant-steer-43kmh-aux-10000", "car-201", 10000),
                       ("car-201-rocker-a-constant-steer-43kmh-aux-2250", "car-201-rocker-a", 2250),
                       ("car-201-rocker-b-constant-steer-43kmh-aux-2250", "car-201-rocker-b", 2250)]:
    v = json.load(open(f"presets/vehicles/{veh}.json"))
    v["suspension"]["aux_damper_rate_ns_per_m"] = aux
    save(slug, dict(
        name=f"Car-201 ({veh}), 3 deg constant steer, 43 km/h, auxiliary damper {aux} Ns/m (Figs 6.17-6.21)",
        notes="Ch. 6.6.1.1: 'a path improvement of up to 7 cm with 10000 Ns/m'. Vary vehicle.suspension.aux_damper_rate_ns_per_m.",
        model="4dof", speed_kmh=43, duration_s=4, vehicle=v,
        manoeuvre=dict(kind="constant_steer", steer_deg=3)))
# closed loop
for v in [10, 20, 50, 60]:
    for m in ["2dof", "4dof"]:
        save(f"b1-passenger-path-{kmh_slug(v)}-{m}", dict(
            name=f"Fuzzy Pilot, 1200 kg car (B1), {v} km/h, {m.upper()}",
            notes="B1 Table 2 (2DOF and 3DOF) came from an earlier two-input controller; this uses D1/D2.",
            model=m, speed_kmh=v, duration_s=path_duration(B1_PATH, v), vehicle="passenger-1200-b1",
            manoeuvre=dict(kind="path", points_m=B1_PATH)))
for v in [10, 20, 30, 40, 45, 47.5, 50, 55, 60]:
    for m in ["2dof", "4dof"]:
        save(f"fs-table-5-1-{kmh_slug(v)}-{m}", dict(
            name=f"Fuzzy Pilot, Formula Student (Table 5.1), {v:g} km/h, {m.upper()}",
            notes="Table 5.1 path; Table 5.2 reports 45-60 km/h. 'All points hit almost without error up to 45 km/h'.",
            model=m, speed_kmh=v, duration_s=path_duration(FS_PATH, v), vehicle="fs-table-5-1",
            manoeuvre=dict(kind="path", points_m=FS_PATH)))
save("lane-change-fig-5-41-25kmh-4dof", dict(
    name="Lane-change series (Fig 5.41), Formula Student, 25 km/h, 4DOF",
    model="4dof", speed_kmh=25, duration_s=path_duration(LANE, 25), vehicle="fs-table-5-1",
    manoeuvre=dict(kind="path", points_m=LANE)))
for v in [40, 48]:
    for veh in ["car-201", "car-201-rocker-a", "car-201-rocker-b"]:
        for aux in [0, 2250]:
            sus = json.load(open(f"presets/vehicles/{veh}.json"))
            sus["suspension"]["aux_damper_rate_ns_per_m"] = aux
            save(f"{veh}-path-{v}kmh-aux-{aux}", dict(
                name=f"Car-201 path ({veh}), {v} km/h, auxiliary damper {aux} Ns/m (Figs 6.24-6.34)",
                model="4dof", speed_kmh=v, duration_s=path_duration(CAR201_PATH, v), vehicle=sus,
                manoeuvre=dict(kind="path", points_m=CAR201_PATH)))
for v in [30, 40]:
    for yc in [False, True]:
        save(f"yaw-slalom-{v}kmh-{'with' if yc else 'without'}-yaw-control", dict(
            name=f"Yaw-control slalom, Car-201 rocker B, {v} km/h, {'with' if yc else 'without'} yaw control (Figs 7.7-7.14)",
            notes="Ch. 7: speed held by the fuzzy throttle/brake rules of D2; yaw-rate error against a 2DOF 50/50 neutral-steer reference, corrected by braking single wheels.",
            model="4dof", speed_kmh=v, duration_s=path_duration(SLALOM, v), vehicle="car-201-rocker-b",
            manoeuvre=dict(kind="path", points_m=SLALOM),
            driver=dict(fis="yaw-control", speed_control=True, yaw_control=yc)))
save("b2-yaw-control-20kmh", dict(
    name="Yaw-control paper (B2): Formula Student, 20 km/h, with yaw control",
    notes="B2's controller is four-wheel drive; this preset uses the ch. 7 controller (D2, rear-wheel drive, single-wheel braking) instead.",
    model="4dof", speed_kmh=20, duration_s=path_duration(B2_PATH, 20), vehicle="fs-table-5-1",
    manoeuvre=dict(kind="path", points_m=B2_PATH),
    driver=dict(fis="yaw-control", speed_control=True, yaw_control=True)))
print(len(os.listdir(OUT)), "scenarios")
