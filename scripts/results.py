#!/usr/bin/python3
"""Tables, figures and KML from soarsim's HDF5 output (paper section VI).

Run with Debian's /usr/bin/python3 (python3-h5py, python3-matplotlib,
python3-numpy). Every command reads files that soarsim wrote and writes one
output, atomically (a temporary file renamed into place):

  results.py table2 RUN.h5 OUT.md           detection and identification times (Table II)
  results.py table3 SWEEP_DIR OUT.md        mission time and thermals per UAV count (Table III)
  results.py trajectory RUN.h5 FIELD.h5 OUT.png [--title T]   Figs. 6 and 8
  results.py profile RUN.h5 OUT.png         vertical profile, detections marked (Fig. 7)
  results.py kml RUN.h5 OUT.kml             trajectories for Google Earth (Fig. 10)
  results.py calibration SWEEP_DIR OUT.md SENSITIVITY.md --scenario F --single-uav RUN.h5
             [--refine DIR...]              the calibration against Table III and its sensitivity
  results.py refine SWEEP_DIR [--earlier DIR...]
                                            the next round of half steps around the best point (to stdout)
"""

import argparse
import csv
import math
import os
import re
import statistics
import sys
import tempfile

import h5py
import numpy as np

import matplotlib

matplotlib.use("Agg")  # headless: files only
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import patheffects  # noqa: E402

# The paper's Table III: UAVs -> (mission time mean, std, thermals detected mean, std).
PAPER_TABLE3 = {
    1: (1345.31, 57.20, 4.63, 1.51),
    2: (759.92, 42.02, 4.81, 1.68),
    3: (498.844, 36.01, 5.75, 1.92),
    4: (466.24, 44.03, 6.89, 0.84),
    5: (344.25, 31.63, 5.73, 1.34),
}
# The paper's Table II: thermal -> elapsed time (s) of its detection.
PAPER_TABLE2 = [("4", 140.127), ("1", 273.527), ("N3", 236.468), ("7", 448.528),
                ("5", 535.565), ("10", 833.640), ("12", 1089.557)]
# The clock times the paper prints beside them (10:15:44.899, ...), in seconds.
PAPER_TABLE2_CLOCK_S = [36944.899, 37078.299, 37149.420, 37253.300, 37340.337, 37638.412, 37894.329]

DETECTION_FIRST, DETECTION_REPASS = 0, 1


def write_atomically(path, write):
    """Calls write(temporary path), then renames it to path."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=os.path.basename(path) + ".tmp-")
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def write_text(path, text):
    def write(tmp):
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
    write_atomically(path, write)


def save_figure(fig, path):
    write_atomically(path, lambda tmp: fig.savefig(tmp, format="png", dpi=130))
    plt.close(fig)


def soarsim_module():
    """The soarsim Python module: the installed one, else the build tree's (build/python)."""
    try:
        import soarsim
    except ImportError:
        sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))
        import soarsim
    return soarsim


def thermal_names(run):
    """The paper's names: thermals alive at the start are 1, 2, ...; those born
    later N1, N2, ... in order of birth. run: an open run file, or its
    /thermals/all as an array."""
    names = {}
    start = later = 0
    every = run["thermals/all"][:] if isinstance(run, h5py.File) else run
    for t in sorted(every, key=lambda t: (t["birth_s"], t["id"])):
        if t["birth_s"] <= 0.0:
            start += 1
            names[int(t["id"])] = str(start)
        else:
            later += 1
            names[int(t["id"])] = "N%d" % later
    return names


def minimum_altitude_m(run):
    """uavs.min_altitude_m from the scenario text the run file keeps (None if unset)."""
    text = run["meta"].attrs.get("scenario_yaml", "")
    match = re.search(r"^\s*min_altitude_m:\s*([0-9.eE+-]+)", text, re.MULTILINE)
    return float(match.group(1)) if match else None


def events(run, name):
    return run["events/" + name][:]


def mean_std(values):
    if not values:
        return float("nan"), float("nan")
    return statistics.mean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


# ---------------------------------------------------------------- Table II

def table2(run_path, out_path):
    run = soarsim_module().read_run(run_path)  # no file to keep open
    names = thermal_names(run.thermals)
    detected = run.events["thermal_detected"]
    identified = run.events["thermal_identified"]
    summary = run.summary
    rows = {}
    for d in detected:
        truth = int(d["truth_id"])
        if truth < 0:
            continue  # a false detection: no true thermal there
        row = rows.setdefault(truth, {"first": float(d["t_s"]), "identified": None,
                                      "passes": 0, "error": float("nan")})
        row["passes"] += 1
    for i in identified:
        truth = int(i["truth_id"])
        if truth in rows and rows[truth]["identified"] is None:
            rows[truth]["identified"] = float(i["t_s"])
            rows[truth]["error"] = float(i["centre_error_m"])
    lines = [
        "# Table II: detection and identification of thermals (single UAV)",
        "",
        "Ours: `%s`, seed %d, mission %s in %.1f s, %d false detections." % (
            os.path.basename(run_path), int(summary["seed"]),
            "complete" if summary["mission_complete"] else "NOT complete",
            float(summary["elapsed_s"]), int(summary["false_detections"])),
        "A thermal is detected on a pass (Algorithm 1) and identified on its second pass",
        "(the thermal points of the Mission Planner, or any later crossing).",
        "",
        "| thermal | detected (s) | identified (s) | passes | centre error when identified (m) |",
        "|---|---|---|---|---|",
    ]
    for truth, row in sorted(rows.items(), key=lambda kv: kv[1]["first"]):
        lines.append("| %s | %.1f | %s | %d | %s |" % (
            names.get(truth, str(truth)), row["first"],
            "%.1f" % row["identified"] if row["identified"] is not None else "-",
            row["passes"], "%.1f" % row["error"] if not math.isnan(row["error"]) else "-"))
    start = PAPER_TABLE2_CLOCK_S[0] - PAPER_TABLE2[0][1]  # the mission's start by its first row
    lines += ["", "The paper's Table II (elapsed time of each detection, one mission), with the",
              "elapsed time its own clock column gives (clock time less the start, 10:13:24.772):", "",
              "| thermal | elapsed (s) | from its clock time (s) |", "|---|---|---|"]
    lines += ["| %s | %.1f | %.1f |" % (name, t, clock - start)
              for (name, t), clock in zip(PAPER_TABLE2, PAPER_TABLE2_CLOCK_S)]
    lines += ["", "The paper is inconsistent for N3: its clock time gives %.1f s, not the printed %.1f s "
              "(every other row agrees to the millisecond), so N3 came after thermal 1, not before." % (
                  PAPER_TABLE2_CLOCK_S[2] - start, PAPER_TABLE2[2][1]), ""]
    write_text(out_path, "\n".join(lines))


# --------------------------------------------------------------- Table III

def read_sweep(folder):
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        return list(csv.DictReader(f))


def sweep_scenario(folder, rows):
    """The scenario file a sweep ran, from its first run file's /meta."""
    with h5py.File(os.path.join(folder, rows[0]["file"]), "r") as run:
        return str(run["meta"].attrs.get("scenario_file", ""))


def table3(folder, out_path):
    rows = read_sweep(folder)
    counts = sorted({int(r["uavs"]) for r in rows})
    scenario = sweep_scenario(folder, rows)
    lines = [
        "# Table III: missions with %s cooperative UAVs" % (
            "%d to %d" % (counts[0], counts[-1]) if len(counts) > 1 else "%d" % counts[0]),
        "",
        "Ours: `soarsim sweep %s` into `%s`, %d runs per UAV count that vary the UAVs'" % (
            scenario, os.path.relpath(folder), len(rows) // len(counts)),
        "initial positions over one wind map (mean +- std over the runs). Paper: its Table III.",
        "",
        "| UAVs | complete | mission time (s) | paper (s) | ours / paper | thermals detected | paper | "
        "identified | climbs | losses of separation | lowest altitude (m) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    ratios = {}
    detection_ratios = {}
    means = {}
    for n in counts:
        mine = [r for r in rows if int(r["uavs"]) == n]
        t, t_sd = mean_std([float(r["elapsed_s"]) for r in mine])
        d, d_sd = mean_std([int(r["thermals_detected"]) for r in mine])
        ident, ident_sd = mean_std([int(r["thermals_identified"]) for r in mine])
        complete = sum(int(r["mission_complete"]) for r in mine)
        losses = sum(int(r["separation_losses"]) for r in mine)
        lowest = min(float(r["min_altitude_m"]) for r in mine)
        climbs = statistics.mean(int(r["thermal_climbs"]) for r in mine)
        paper = PAPER_TABLE3.get(n)
        means[n] = t
        if paper:
            ratios[n] = t / paper[0]
            detection_ratios[n] = d / paper[2]
        lines.append("| %d | %d/%d | %.1f +- %.1f | %s | %s | %.2f +- %.2f | %s | %.2f +- %.2f | %.1f | %d | %.1f |" % (
            n, complete, len(mine), t, t_sd,
            "%.1f +- %.1f" % paper[:2] if paper else "-",
            "%.2f" % ratios[n] if paper else "-",
            d, d_sd, "%.2f +- %.2f" % paper[2:] if paper else "-",
            ident, ident_sd, climbs, losses, lowest))
    total_losses = sum(int(r["separation_losses"]) for r in rows)
    incomplete = sum(1 for r in rows if not int(r["mission_complete"]))
    lowest = min(float(r["min_altitude_m"]) for r in rows)
    trend = all(means[a] > means[b] for a, b in zip(counts, counts[1:]))
    lines += [
        "",
        "Across all %d runs: %d losses of separation, %d missions not complete (a UAV "
        "below its minimum altitude fails its mission), lowest altitude reached %.1f m. "
        "More UAVs, shorter missions: %s. (Wall times are in the sweep's summary.csv; "
        "this table holds only seeded results, so it is the same on every rerun.)" % (
            len(rows), total_losses, incomplete, lowest,
            "yes, at every step" if trend else "NO"),
    ]
    # About the paper's scenario only: its open values are calibrated.
    if (ratios or detection_ratios) and os.path.basename(scenario) == "paper_table3.yaml":
        within = sum(abs(r - 1) <= 0.15 for r in list(ratios.values()) + list(detection_ratios.values()))
        lines += ["", "## Against the paper", "",
                  "- Mission time %.0f-%.0f %% and thermals detected (distinct true thermals) %.0f-%.0f %% "
                  "of the paper's; %d of the %d means within 15 %%." % (
                      100 * min(ratios.values()), 100 * max(ratios.values()),
                      100 * min(detection_ratios.values()), 100 * max(detection_ratios.values()),
                      within, len(ratios) + len(detection_ratios)),
                  "- The values the paper leaves open (thermal radius, area, starting altitude, climb "
                  "ceiling, H_threshold, the thermal model) are the best point of a calibration sweep "
                  "against this table: `results/calibration.md` (grid, criterion, residuals, Table II "
                  "held out) and `results/sensitivity.md`.",
                  "- The paper's means (4.63, 4.81, ...) are not multiples of 1/10, so they are not plain "
                  "means of ten integer counts; both counting rules were tried in the calibration."]
        if len(counts) > 1:
            lines.append("- The paper's trend, more UAVs and shorter missions, %s." % (
                "holds at every step" if trend else "does NOT hold at every step here"))
    lines.append("")
    write_text(out_path, "\n".join(lines))


# ----------------------------------------------------------------- figures

def uav_ids(run):
    return sorted(int(k) for k in run["uavs"].keys())


def trajectory(run_path, field_path, out_path, title):
    """Tracks over the wind map at one time. Thermal labels are outlined so they
    read on dark cells; a track is drawn under them and thin where it climbs, so
    a climb does not hide its thermal; the axes hold every track, also one that
    leaves the area; the caption says the map is one instant of drifting thermals."""
    with h5py.File(run_path, "r") as run, h5py.File(field_path, "r") as field:
        w = field["wind_map/w"][:]
        x = field["wind_map/x_m"][:]
        y = field["wind_map/y_m"][:]
        t_map = float(field["wind_map"].attrs["t_s"])
        names = thermal_names(run)
        fig, ax = plt.subplots(figsize=(7.5, 7.4))
        mesh = ax.pcolormesh(x, y, w, cmap="RdBu_r", vmin=-3.0, vmax=3.0, shading="nearest", zorder=0)
        fig.colorbar(mesh, ax=ax, label="vertical wind at t = %.0f s (m/s)" % t_map)
        outline = [patheffects.withStroke(linewidth=2.5, foreground="white")]
        for truth in field["thermals/truth"][:]:
            ax.annotate(names.get(int(truth["id"]), str(int(truth["id"]))),
                        (truth["x_m"], truth["y_m"]), fontsize=8, ha="center", va="center",
                        color="black", zorder=5, path_effects=outline)
        colours = plt.cm.tab10.colors
        lo, hi = [x.min(), y.min()], [x.max(), y.max()]
        for k, uav in enumerate(uav_ids(run)):
            track = run["uavs/%d" % uav]
            tx, ty, mode = track["x_m"][:], track["y_m"][:], track["mode"][:]
            glide = np.where(mode == 1, np.nan, tx)
            ax.plot(glide, ty, lw=1.0, color=colours[k % 10], label="UAV %d" % uav, zorder=2)
            ax.plot(np.where(mode == 1, tx, np.nan), ty, lw=0.4, color=colours[k % 10], alpha=0.6, zorder=2)
            ax.plot(tx[0], ty[0], "o", color=colours[k % 10], mec="black", zorder=3,
                    label="start" if k == 0 else None)
            lo = [min(lo[0], tx.min()), min(lo[1], ty.min())]
            hi = [max(hi[0], tx.max()), max(hi[1], ty.max())]
        ax.plot(run["pois/x_m"][:], run["pois/y_m"][:], "k.", ms=5, label="PoI", zorder=3)
        det = events(run, "thermal_detected")
        first = det[det["kind"] == DETECTION_FIRST]
        ax.plot(first["x_m"], first["y_m"], "^", mfc="none", mec="black", ms=8,
                label="detection (estimated centre)", zorder=4)
        margin = 50.0
        ax.set_xlim(lo[0] - margin, hi[0] + margin)
        ax.set_ylim(lo[1] - margin, hi[1] + margin)
        ax.set_xlabel("x (m, east)")
        ax.set_ylabel("y (m, north)")
        ax.set_aspect("equal")
        ax.set_title(title)
        ax.legend(loc="upper right", fontsize=7)
        fig.text(0.5, 0.01, "Thermals drift (Table I: 0.5 m/s) and are born and die: the map is t = %.0f s, "
                 "the tracks the whole mission; a thin track is a climb." % t_map, ha="center", fontsize=7)
        save_figure(fig, out_path)


def profile(run_path, out_path):
    with h5py.File(run_path, "r") as run:
        names = thermal_names(run)
        fig, ax = plt.subplots(figsize=(9, 4.5))
        for uav in uav_ids(run):
            track = run["uavs/%d" % uav]
            ax.plot(track["t_s"][:], track["z_m"][:], lw=1.0, label="UAV %d altitude" % uav)
        det = events(run, "thermal_detected")
        ident = events(run, "thermal_identified")
        zs = {}
        for uav in uav_ids(run):
            track = run["uavs/%d" % uav]
            zs[uav] = (track["t_s"][:], track["z_m"][:])

        def z_at(uav, t):
            ts, z = zs[uav]
            return float(np.interp(t, ts, z))

        for d in det[det["kind"] == DETECTION_FIRST]:
            ax.plot(d["t_s"], z_at(int(d["uav"]), d["t_s"]), "^", color="tab:orange", ms=8)
            ax.annotate(names.get(int(d["truth_id"]), "?"), (d["t_s"], z_at(int(d["uav"]), d["t_s"])),
                        textcoords="offset points", xytext=(0, 8), ha="center", fontsize=8)
        first_identification = {}
        for i in ident:  # later passes refine a belief: mark its first identification
            first_identification.setdefault(int(i["thermal"]), i)
        for i in first_identification.values():
            ax.plot(i["t_s"], z_at(int(i["uav"]), i["t_s"]), "s", mfc="none", mec="tab:green", ms=8)
        for uav in uav_ids(run):  # climbs: the track's mode is climb (1) while circling up
            track = run["uavs/%d" % uav]
            t, mode = track["t_s"][:], track["mode"][:]
            start = None
            for k in range(len(t)):
                if mode[k] == 1 and start is None:
                    start = t[k]
                if start is not None and (mode[k] != 1 or k == len(t) - 1):
                    ax.axvspan(start, t[k], color="tab:red", alpha=0.12, lw=0)
                    start = None
        ax.plot([], [], "s", color="tab:red", alpha=0.3, label="climb in a thermal")
        ax.plot([], [], "^", color="tab:orange", label="first detection")
        ax.plot([], [], "s", mfc="none", mec="tab:green", label="identification")
        floor = minimum_altitude_m(run)
        if floor is not None:
            ax.axhline(floor, color="grey", ls=":", lw=1, label="minimum altitude")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("altitude (m)")
        ax.set_title("Vertical profile: detections, identifications and climbs")
        ax.legend(fontsize=8)
        save_figure(fig, out_path)


def flight(run_path, out_path, title):
    """A real flight's file (soarsim igc --out): the track with its circling climbs
    and the detections' centre estimates, and the vertical profile."""
    with h5py.File(run_path, "r") as run:
        track = run["uavs/0"]
        t, x, y, z = (track[k][:] for k in ("t_s", "x_m", "y_m", "z_m"))
        climbs = run["climbs"][:]
        det = run["detections"][:]
        signal = run["meta"].attrs.get("signal", "")
        fig, (top, side) = plt.subplots(1, 2, figsize=(13, 5.5), gridspec_kw={"width_ratios": [1, 1.4]})
        top.plot(x / 1000, y / 1000, lw=0.6, color="grey", label="track")
        top.plot(climbs["x_m"] / 1000, climbs["y_m"] / 1000, "o", mfc="none", mec="tab:red", ms=7,
                 label="circling climb (mean centre)")
        top.plot(det["centroid_x_m"] / 1000, det["centroid_y_m"] / 1000, ".", color="tab:blue", ms=3,
                 label="detection (centroid estimate)")
        top.set_xlabel("east (km)")
        top.set_ylabel("north (km)")
        top.set_aspect("equal")
        top.legend(fontsize=7)
        side.plot(t / 60, z, lw=0.7, color="black", label="altitude")
        for c in climbs:
            side.axvspan(c["start_s"] / 60, c["end_s"] / 60, color="tab:red", alpha=0.15, lw=0)
        side.plot(det["t_s"] / 60, det["z_m"], "|", color="tab:blue", ms=8, label="detection (%s)" % signal)
        side.plot([], [], "s", color="tab:red", alpha=0.3, label="circling climb")
        side.set_xlabel("t (min after the first fix)")
        side.set_ylabel("altitude (m)")
        side.legend(fontsize=7)
        fig.suptitle(title)
        save_figure(fig, out_path)


# ------------------------------------------------------------- calibration

def swept_keys(rows):
    keys = list(rows[0].keys())
    return keys[1:keys.index("mission_complete")]


def point_fit(rows, counting):
    """Ratios ours / paper per UAV count (time, detections), the worst relative
    error, and the RMS of the log ratios; None if a mission failed or separation was lost."""
    if any(r["mission_complete"] != "1" or int(r["separation_losses"]) for r in rows):
        return None
    fit = {"time": {}, "det": {}, "time_sd": {}, "det_sd": {}, "time_mean": {}, "det_mean": {}}
    logs = []
    for n, paper in PAPER_TABLE3.items():
        mine = [r for r in rows if int(r["uavs"]) == n]
        if not mine:
            return None
        t, t_sd = mean_std([float(r["elapsed_s"]) for r in mine])
        d, d_sd = mean_std([float(r[counting]) for r in mine])
        fit["time"][n], fit["det"][n] = t / paper[0], d / paper[2]
        fit["time_mean"][n], fit["time_sd"][n], fit["det_mean"][n], fit["det_sd"][n] = t, t_sd, d, d_sd
        logs += [math.log(t / paper[0]), math.log(max(d, 1e-9) / paper[2])]
    # The relative error of a mean is |ours - paper| / paper, as the target reads
    # ("within 15 % of the paper's").
    fit["worst"] = max(abs(r - 1) for ratios in (fit["time"], fit["det"]) for r in ratios.values())
    fit["rms"] = math.sqrt(statistics.mean(x * x for x in logs))
    return fit


def grid_of(rows):
    keys = swept_keys(rows)
    points = {}
    for r in rows:
        points.setdefault(tuple(r[k] for k in keys), []).append(r)
    return keys, points


def scenario_values(path, keys):
    """The values the scenario file holds for the swept keys (YAML text, as swept)."""
    import yaml
    doc = yaml.safe_load(open(path))

    def value(key):
        node = doc
        for part in key.split("."):
            node = (node or {}).get(part) if isinstance(node, dict) else None
        return node
    out = []
    for k in keys:
        v = value(k)
        if isinstance(v, dict):
            v = "{" + ", ".join("%s: %s" % (a, b) for a, b in v.items() if a in ("width_m", "height_m")) + "}"
        out.append(None if v is None else str(v))
    return out


def same_value(file_value, swept_value):
    if file_value is None:
        return False
    try:
        return float(file_value) == float(swept_value)
    except ValueError:
        return file_value.replace(" ", "") == swept_value.replace(" ", "")


def held_out_table2(run_path):
    """Table II and Fig. 7 from the single-UAV run of the calibrated scenario."""
    with h5py.File(run_path, "r") as run:
        det = events(run, "thermal_detected")
        # Each true thermal once, at its first pass detected (two beliefs of one
        # thermal are one thermal detected, as results/table2.md counts them).
        firsts = {}
        for d in det:
            if int(d["truth_id"]) >= 0:
                firsts.setdefault(int(d["truth_id"]), float(d["t_s"]))
        first = sorted(firsts.values())
        track = run["uavs/0"]
        z, mode = track["z_m"][:], track["mode"][:]
        gains, start = [], None
        for k in range(len(z)):
            if mode[k] == 1 and start is None:
                start = z[k]
            if start is not None and (mode[k] != 1 or k == len(z) - 1):
                gains.append(z[k] - start)
                start = None
    paper = [t for _, t in PAPER_TABLE2]
    return [
        "| | ours (calibrated single UAV) | paper (Table II, Fig. 7) |",
        "|---|---|---|",
        "| thermals detected | %d | %d |" % (len(first), len(paper)),
        "| detection times (s) | %s | %s |" % (", ".join("%.0f" % t for t in first) or "-",
                                               ", ".join("%.0f" % t for t in sorted(paper))),
        "| climbs, height gained (m) | %s | one, about 140 |" % (", ".join("%.0f" % g for g in gains) or "none"),
    ]


def calibration_table(keys, ranked):
    lines = ["| rank | " + " | ".join("`%s`" % k for k in keys) + " | counting | worst | log RMS |",
             "|" + "---|" * (len(keys) + 4)]
    for i, (fit, point, counting) in enumerate(ranked[:10]):
        lines.append("| %d | %s | %s | %.1f %% | %.3f |" % (i + 1, " | ".join(point), counting,
                                                          100 * fit["worst"], fit["rms"]))
    return lines


def residual_table(fit):
    lines = ["| UAVs | mission time (s) | paper | ours / paper | thermals detected | paper | ours / paper |",
             "|---|---|---|---|---|---|---|"]
    for n, paper in PAPER_TABLE3.items():
        lines.append("| %d | %.1f +- %.1f | %.1f | %.2f | %.2f +- %.2f | %.2f | %.2f |" % (
            n, fit["time_mean"][n], fit["time_sd"][n], paper[0], fit["time"][n],
            fit["det_mean"][n], fit["det_sd"][n], paper[2], fit["det"][n]))
    return lines


def rank_points(points):
    """Every (fit, point, counting rule) that qualifies, best first (the criterion)."""
    ranked = []
    for counting in ("thermals_detected", "detections"):
        for point, rs in points.items():
            fit = point_fit(rs, counting)
            if fit:
                ranked.append((fit, point, counting))
    ranked.sort(key=lambda x: (x[0]["worst"], x[0]["rms"]))
    return ranked


def _format_number(x):
    return "%d" % x if float(x).is_integer() else "%.15g" % x


def _numbers(v):
    """A swept value as numbers: a float, a dict of floats for a mapping (an area
    given as {width_m: .., height_m: ..}) or a list of floats for a sequence (a
    range such as [1000, 1600]); None for a name."""
    try:
        return float(v)  # YAML 1.1 would read 1e3 as a string
    except ValueError:
        pass
    import yaml
    x = yaml.safe_load(v)

    def number(y):
        return isinstance(y, (int, float)) and not isinstance(y, bool)
    if isinstance(x, dict) and x and all(number(y) for y in x.values()):
        return {k: float(y) for k, y in x.items()}
    if isinstance(x, list) and x and all(number(y) for y in x):
        return [float(y) for y in x]
    return None


def _elements(n):
    """The numbers of a swept value as (name, number) pairs: one for a number."""
    if isinstance(n, dict):
        return list(n.items())
    if isinstance(n, list):
        return list(enumerate(n))
    return [(None, n)]


def _shifted(best, delta, times):
    """best + times * delta, in best's notation (element by element for a mapping or a sequence)."""
    b = _numbers(best)
    moved = [(k, x + times * d) for (k, x), (_, d) in zip(_elements(b), _elements(delta))]
    if isinstance(b, dict):
        return "{" + ", ".join("%s: %s" % (k, _format_number(x)) for k, x in moved) + "}"
    if isinstance(b, list):
        return "[" + ", ".join(_format_number(x) for _, x in moved) + "]"
    return _format_number(moved[0][1])


def _distance(a, b):
    """How far apart two swept values are (the largest difference, element by element)."""
    return max(abs(x - y) for (_, x), (_, y) in zip(_elements(_numbers(a)), _elements(_numbers(b))))


def _half_step(grid_values, value):
    """Half the grid's step at value: from the grid value nearest to it towards that
    value's nearer neighbour (element by element for a mapping or a sequence)."""
    at = min(range(len(grid_values)), key=lambda j: _distance(grid_values[j], value))
    around = [grid_values[j] for j in (at - 1, at + 1) if 0 <= j < len(grid_values)]
    neighbour = min(around, key=lambda v: _distance(grid_values[at], v))
    a, b = _numbers(grid_values[at]), _numbers(neighbour)
    half = [(k, 0.5 * abs(y - x)) for (k, x), (_, y) in zip(_elements(a), _elements(b))]
    return dict(half) if isinstance(a, dict) else [x for _, x in half] if isinstance(a, list) else half[0][1]


def refine(sweep, earlier=()):
    """Prints one line per numeric open value: the sweep arguments (tab separated,
    the value's key first) that hold every other value at the best point so far (over
    the grid and the earlier refinement sweeps) and try this one half a grid step on
    either side, leaving out the points already run. Nothing once no value has a
    point left to try around the best: the search has converged."""
    keys, grid = grid_of(read_sweep(sweep))
    points = dict(grid)
    for folder in earlier:
        points.update(grid_of(read_sweep(folder))[1])
    _, best, _ = rank_points(points)[0]
    for i, k in enumerate(keys):
        values = sorted({p[i] for p in grid}, key=_value_order)
        if len(values) < 2 or _numbers(best[i]) is None:
            continue
        half = _half_step(values, best[i])
        tried = []
        for times in (-1.0, 1.0):
            v = _shifted(best[i], half, times)
            if tuple(v if j == i else best[j] for j in range(len(keys))) not in points and v not in tried:
                tried.append(v)
        if not tried:
            continue
        args = [k]
        for j, other in enumerate(keys):
            args += ["--set", "%s=%s" % (other, ",".join(tried) if j == i else best[j])]
        print("\t".join(args))


def refinement_table(keys, coarse_best, counting, refined):
    """One row per refined point: the value it changes, and its fit under the rank-1 rule."""
    lines = ["| open value | tried (rank 1 of the grid: %s) | worst | log RMS | 1 UAV time / paper | 4 UAVs time / paper |"
             % "; ".join(coarse_best), "|---|---|---|---|---|---|"]
    for point, rs in sorted(refined.items(), key=lambda kv: [_value_order(v) for v in kv[0]]):
        changed = [i for i in range(len(keys)) if point[i] != coarse_best[i]]
        fit = point_fit(rs, counting)
        lines.append("| %s | %s | %s | %s | %s | %s |" % (
            ", ".join("`%s`" % keys[i] for i in changed), ", ".join(point[i] for i in changed),
            "%.1f %%" % (100 * fit["worst"]) if fit else "does not qualify",
            "%.3f" % fit["rms"] if fit else "-", "%.2f" % fit["time"][1] if fit else "-",
            "%.2f" % fit["time"][4] if fit else "-"))
    return lines


def grid_text(keys, points):
    return "; ".join("`%s` in {%s}" % (k, ", ".join(sorted({p[i] for p in points}, key=_value_order)))
                     for i, k in enumerate(keys))


def calibration(sweep, out_path, sensitivity_path, command, scenario, single_uav, refine_sweeps=(),
                refine_command=""):
    """The grid's points ranked by the criterion; with refine_sweeps (scripts/calibrate.sh's
    second stage, from `refine`), their points ranked with the grid's. The sensitivity
    is the grid's, around its own rank 1 (the wider steps average the runs' noise)."""
    rows = read_sweep(sweep)
    keys, coarse = grid_of(rows)
    coarse_fit, coarse_best, coarse_counting = rank_points(coarse)[0]
    refined = {}
    for folder in refine_sweeps:
        refine_keys, more = grid_of(read_sweep(folder))
        if refine_keys != keys:
            sys.exit("results.py: %s swept %s, not the calibration's %s" % (folder, refine_keys, keys))
        refined.update({p: rs for p, rs in more.items() if p not in coarse})
    points = {**coarse, **refined}
    ranked = rank_points(points)
    fit, best, counting = ranked[0]
    held = scenario_values(scenario, keys)
    holds = all(same_value(f, b) for f, b in zip(held, best))
    within = sum(abs(r - 1) <= 0.15 for d in (fit["time"], fit["det"]) for r in d.values())
    lines = ["# Calibration of the values the paper leaves open (Table III)", "", "    " + command, "",
             "The grid: %s; %d points, ten runs of 1 to 5 UAVs each (the runs, and seeds, of Table III), "
             "%d missions." % (grid_text(keys, coarse), len(coarse), len(rows)),
             "Two counting rules for the paper's \"thermals detected\": distinct true thermals detected "
             "(`thermals_detected`) or detection events (`detections`).", ""]
    if refined:
        lines += ["Then a local search from the grid's rank 1 (`scripts/results.py refine`), in rounds: "
                  "around the best point so far, each numeric value moved half a grid step to either "
                  "side, the others held, leaving out points already run, until a round finds nothing "
                  "left to try (at most four rounds); %d points, %d missions:" % (
                      len(refined), sum(len(rs) for rs in refined.values())), "",
                  "    " + refine_command, ""]
    lines += ["Criterion: among the points where every mission is complete and no separation is lost, the "
              "smallest worst relative error over the ten means of Table III (mission time and thermals "
              "detected, 1 to 5 UAVs: the target is every one within 15 %%), ties broken by the RMS of the "
              "log ratios. %d of the %d point-and-rule pairs qualify." % (len(ranked), 2 * len(points)), "",
              "## The best points", ""] + calibration_table(keys, ranked)
    if refined:
        lines += ["", "## The local search: half steps from the grid's rank 1 (counting `%s`)" % coarse_counting,
                  ""] + refinement_table(keys, coarse_best, coarse_counting, refined) + [
                  "", "The grid's rank 1 (worst %.1f %%) %s." % (
                      100 * coarse_fit["worst"],
                      "stays the best point" if best == coarse_best else
                      "is beaten by a point of the local search")]
    lines += ["", "## The fit's residual per UAV count (rank 1: %s; counting `%s`)" % (
                  ", ".join("`%s` = %s" % kv for kv in zip(keys, best)), counting), ""] + residual_table(fit) + [
              "", "%d of the 10 means are within 15 %% of the paper's; the worst is %.1f %% off. "
              "`%s` %s the rank-1 values." % (within, 100 * fit["worst"], scenario,
                                              "holds" if holds else "does NOT hold"),
              "", "## Table II, held out of the fit", ""] + held_out_table2(single_uav) + [""]
    write_text(out_path, "\n".join(lines))
    sensitivity(keys, coarse, coarse_best, coarse_counting, sensitivity_path, command)


def headline(rows, counting):
    out = {}
    for n in PAPER_TABLE3:
        mine = [r for r in rows if int(r["uavs"]) == n]
        out["time %d UAV%s (s)" % (n, "" if n == 1 else "s")] = statistics.mean(float(r["elapsed_s"]) for r in mine)
    for n in PAPER_TABLE3:
        mine = [r for r in rows if int(r["uavs"]) == n]
        out["detected %d UAV%s" % (n, "" if n == 1 else "s")] = statistics.mean(float(r[counting]) for r in mine)
    out["speed-up 1 to 2 UAVs"] = out["time 1 UAV (s)"] / out["time 2 UAVs (s)"]
    out["losses of separation (50 runs)"] = sum(int(r["separation_losses"]) for r in rows)
    return out


def sensitivity(keys, points, best, counting, out_path, command):
    """Per axis, around the calibrated point: the change of each headline per unit
    change of the value (central difference where both neighbours exist); for a
    named value, the change to each other value."""
    base = headline(points[best], counting)
    columns = []
    for i, k in enumerate(keys):
        values = sorted({p[i] for p in points}, key=_value_order)
        at = values.index(best[i])
        def other(v):
            p = list(best)
            p[i] = v
            return points.get(tuple(p))
        if _is_number(best[i]):
            lo = values[at - 1] if at > 0 else best[i]
            hi = values[at + 1] if at + 1 < len(values) else best[i]
            if lo == hi:
                continue
            a, b = headline(other(lo), counting), headline(other(hi), counting)
            unit = "m/s" if k.endswith("_mps") else "m" if k.endswith("_m") else "unit"
            columns.append(("d/d `%s` (per %s, %s to %s)" % (k, unit, lo, hi),
                            {m: (b[m] - a[m]) / (float(hi) - float(lo)) for m in base}))
        else:
            for v in values:
                if v != best[i]:
                    a = headline(other(v), counting)
                    columns.append(("`%s` %s instead of %s" % (k, v, best[i]), {m: a[m] - base[m] for m in base}))
    lines = ["# Sensitivity of the headline results around the calibrated point", "", "    " + command, "",
             "From the calibration sweep (results/calibration.md), at the rank-1 point (%s; counting `%s`). "
             "Each column: the change of a headline per unit change of one open value, the others held "
             "(a named value, such as an area given as a mapping: the change to it)." % (
                 ", ".join("`%s` = %s" % kv for kv in zip(keys, best)), counting), "",
             "| headline | at the point | " + " | ".join(c[0] for c in columns) + " |",
             "|" + "---|" * (len(columns) + 2)]
    for m, v in base.items():
        lines.append("| %s | %.3g | %s |" % (m, v, " | ".join("%.3g" % c[1][m] for c in columns)))
    write_text(out_path, "\n".join(lines) + "\n")


def _value_order(v):
    n = _numbers(v)
    if isinstance(n, float):
        return (0, (n,), "")
    if isinstance(n, (dict, list)):
        return (1, tuple(n.values()) if isinstance(n, dict) else tuple(n), "")
    return (2, (), v)


def _is_number(v):
    try:
        float(v)
        return True
    except ValueError:
        return False


# --------------------------------------------------------------------- KML

WGS84_A = 6378137.0
WGS84_E2 = 6.69437999014e-3


def to_geodetic(lat0, lon0, x, y):
    """Local east/north metres to latitude and longitude (degrees), tangent-plane
    approximation at the origin: good to centimetres over a few kilometres."""
    phi = math.radians(lat0)
    s = 1.0 - WGS84_E2 * math.sin(phi) ** 2
    meridian = WGS84_A * (1.0 - WGS84_E2) / s ** 1.5
    normal = WGS84_A / math.sqrt(s)
    return (lat0 + math.degrees(y / meridian),
            lon0 + math.degrees(x / (normal * math.cos(phi))))


def kml(run_path, out_path):
    with h5py.File(run_path, "r") as run:
        meta = run["meta"].attrs
        if "origin_latitude_deg" not in meta:
            sys.exit("results.py: %s has no geodetic origin (environment.origin in the scenario)" % run_path)
        lat0 = float(meta["origin_latitude_deg"])
        lon0 = float(meta["origin_longitude_deg"])
        alt0 = float(meta["origin_altitude_m"])

        def coord(x, y, z):
            lat, lon = to_geodetic(lat0, lon0, x, y)
            return "%.7f,%.7f,%.1f" % (lon, lat, alt0 + z)

        parts = ['<?xml version="1.0" encoding="UTF-8"?>',
                 '<kml xmlns="http://www.opengis.net/kml/2.2"><Document>',
                 "<name>%s</name>" % os.path.basename(run_path)]
        colours = ["ff0000ff", "ffff0000", "ff00ff00", "ff00ffff", "ffff00ff"]
        for k, uav in enumerate(uav_ids(run)):
            track = run["uavs/%d" % uav]
            xs, ys, zs = track["x_m"][:], track["y_m"][:], track["z_m"][:]
            parts += ['<Style id="uav%d"><LineStyle><color>%s</color><width>3</width></LineStyle></Style>'
                      % (uav, colours[k % len(colours)]),
                      "<Placemark><name>UAV %d</name><styleUrl>#uav%d</styleUrl>" % (uav, uav),
                      "<LineString><altitudeMode>absolute</altitudeMode><coordinates>",
                      " ".join(coord(x, y, z) for x, y, z in zip(xs, ys, zs)),
                      "</coordinates></LineString></Placemark>"]
        pois = run["pois"] if "pois" in run else {"id": [], "x_m": [], "y_m": []}  # a flight has none
        for pid, x, y in zip(pois["id"][:], pois["x_m"][:], pois["y_m"][:]):
            parts.append("<Placemark><name>PoI%d</name><Point><coordinates>%s</coordinates></Point></Placemark>"
                         % (int(pid) + 1, coord(x, y, 0.0)))
        for t in (run["thermals/all"][:] if "thermals" in run else []):
            parts.append("<Placemark><name>thermal %d (%.1f m/s, r %.0f m)</name><Point><coordinates>%s"
                         "</coordinates></Point></Placemark>" % (
                             int(t["id"]), t["peak_mps"], t["radius_m"], coord(t["x_m"], t["y_m"], 0.0)))
        for k, c in enumerate(run["climbs"][:] if "climbs" in run else []):
            parts.append("<Placemark><name>climb %d (%.1f m/s, %.0f m)</name><Point><coordinates>%s"
                         "</coordinates></Point></Placemark>" % (
                             k + 1, c["climb_mps"], c["gain_m"], coord(c["x_m"], c["y_m"], 0.0)))
        parts.append("</Document></kml>\n")
    write_text(out_path, "\n".join(parts))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("table2"); p.add_argument("run"); p.add_argument("out")
    p = sub.add_parser("table3"); p.add_argument("sweep"); p.add_argument("out")
    p = sub.add_parser("trajectory"); p.add_argument("run"); p.add_argument("field"); p.add_argument("out")
    p.add_argument("--title", default="UAV trajectories over the wind map")
    p = sub.add_parser("profile"); p.add_argument("run"); p.add_argument("out")
    p = sub.add_parser("kml"); p.add_argument("run"); p.add_argument("out")
    p = sub.add_parser("calibration"); p.add_argument("sweep"); p.add_argument("out"); p.add_argument("sensitivity")
    p.add_argument("--made-by", default=""); p.add_argument("--scenario", required=True)
    p.add_argument("--single-uav", required=True)
    p.add_argument("--refine", nargs="*", default=[], help="the second stage's sweeps")
    p.add_argument("--refine-made-by", default="")
    p = sub.add_parser("refine"); p.add_argument("sweep")
    p.add_argument("--earlier", nargs="*", default=[], help="refinement sweeps already run")
    p = sub.add_parser("flight"); p.add_argument("run"); p.add_argument("out")
    p.add_argument("--title", default="A real flight: circling climbs and Algorithm 1's detections")
    a = parser.parse_args()
    if a.command == "table2":
        table2(a.run, a.out)
    elif a.command == "table3":
        table3(a.sweep, a.out)
    elif a.command == "trajectory":
        trajectory(a.run, a.field, a.out, a.title)
    elif a.command == "profile":
        profile(a.run, a.out)
    elif a.command == "calibration":
        calibration(a.sweep, a.out, a.sensitivity, a.made_by, a.scenario, a.single_uav, a.refine,
                    a.refine_made_by)
    elif a.command == "refine":
        refine(a.sweep, a.earlier)
    elif a.command == "flight":
        flight(a.run, a.out, a.title)
    else:
        kml(a.run, a.out)


if __name__ == "__main__":
    main()
