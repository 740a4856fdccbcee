#!/usr/bin/python3
"""The evaluation's figures, drawn from the tables aras-eval writes into DIR:
  fig6_preview_manoeuvre  the plan that raised a curve warning: speed, acceleration, jerk, roll
                          and lateral acceleration against distance (paper Fig. 6)
  fig6_gg_diagram         that plan in the (a_y, a_x) plane with the rider's capability envelope
                          (the diamond) and the tyres' friction ellipse
  fig7_speed_plans        the sequence of preview speed plans as the curve approaches, one line
                          per plan, the warning onset marked (paper Fig. 7)
  fig10_rider_response    mean throttle and longitudinal acceleration from before to after the
                          warning onsets, per HMI setup, with the standard deviation band and the
                          number of onsets (paper Fig. 10)

usage: aras_eval_plot.py DIR FORMAT[,FORMAT...]   (FORMAT: png, svg, pdf)
Debian's interpreter (/usr/bin/python3) with python3-matplotlib; a table without rows draws no
figure.
"""

import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

SETUP_COLOURS = {"off": "tab:gray", "acceptance": "tab:blue", "effective": "tab:red"}


def rows(directory, name):
    with open(os.path.join(directory, name), newline="") as f:
        return list(csv.DictReader(f))


def save(fig, directory, name, formats):
    for fmt in formats:
        fig.savefig(os.path.join(directory, "%s.%s" % (name, fmt)), dpi=120, bbox_inches="tight")
    plt.close(fig)


def column(table, key):
    return [float(r[key]) for r in table]


def preview_manoeuvre(directory, formats, info):
    plan = rows(directory, "fig6_preview_manoeuvre.csv")
    if not plan:
        return
    s = column(plan, "s")
    panels = [
        ("u", "speed [m/s]", 1.0),
        ("a_x", "longitudinal\nacceleration [m/s²]", 1.0),
        ("j_x", "longitudinal\njerk [m/s³]", 1.0),
        ("phi", "roll [deg]", 180.0 / math.pi),
        ("a_y", "lateral\nacceleration [m/s²]", 1.0),
    ]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(7, 9))
    for ax, (key, label, scale) in zip(axes, panels):
        ax.plot(s, [v * scale for v in column(plan, key)], color="tab:blue")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("distance along the lane s [m]")
    axes[0].set_title("Preview manoeuvre that raised the %s warning at %.2f s (%s)"
                      % (info.get("onset_level", ""), float(info.get("onset", "nan")),
                         os.path.basename(info.get("log", ""))), fontsize=10)
    save(fig, directory, "fig6_preview_manoeuvre", formats)

    ax_brake, ax_accel = float(info["ax_brake_max"]), float(info["ax_accel_max"])
    ay, fx, fy = float(info["ay_max"]), float(info["friction_ax_max"]), float(info["friction_ay_max"])
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot([0, ay, 0, -ay, 0], [ax_accel, 0, -ax_brake, 0, ax_accel], color="tab:orange",
            label="capability envelope (%s rider)" % info.get("rider", ""))
    angles = [2 * math.pi * k / 200 for k in range(201)]
    ax.plot([fy * math.sin(a) for a in angles], [fx * math.cos(a) for a in angles],
            color="tab:gray", linestyle="--", label="friction ellipse")
    ax.plot(column(plan, "a_y"), column(plan, "a_x"), color="tab:blue", marker=".",
            markersize=3, label="preview manoeuvre")
    ax.set_xlabel("lateral acceleration a_y [m/s²]")
    ax.set_ylabel("longitudinal acceleration a_x [m/s²]")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("Envelope use of the plan (g-g diagram)", fontsize=10)
    save(fig, directory, "fig6_gg_diagram", formats)


def speed_plans(directory, formats, info):
    table = rows(directory, "fig7_speed_plans.csv")
    if not table:
        return
    plans = {}
    for r in table:
        plans.setdefault(int(r["plan"]), []).append(r)
    times = [float(p[0]["time_from_onset"]) for p in plans.values()]
    earliest, latest = min(times), max(times)
    cmap = plt.get_cmap("viridis")
    fig, ax = plt.subplots(figsize=(8, 5))
    starts = []
    for plan in plans.values():
        t = float(plan[0]["time_from_onset"])
        s, u = column(plan, "s"), column(plan, "u")
        starts.append((s[0], u[0]))
        raised = plan[0]["raised_the_warning"] == "1"
        shade = (t - earliest) / (latest - earliest) if latest > earliest else 0.0
        ax.plot(s, u, color="tab:red" if raised else cmap(shade),
                linewidth=2.2 if raised else 0.8, zorder=3 if raised else 2,
                label="the plan that raised the warning" if raised else None)
        if raised:
            ax.axvline(s[0], color="tab:red", linestyle=":", linewidth=1)
            ax.annotate("%s warning" % info.get("onset_level", ""), (s[0], u[0]),
                        textcoords="offset points", xytext=(4, 6), color="tab:red", fontsize=8)
    starts.sort()
    ax.plot([p[0] for p in starts], [p[1] for p in starts], color="black", linewidth=1.5,
            label="ridden speed (each plan's start)")
    ax.set_xlabel("distance along the lane s [m]")
    ax.set_ylabel("planned speed u [m/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left", fontsize=8)
    ax.set_title("Preview speed plans from %.1f s to %.1f s around the warning onset"
                 % (earliest, latest), fontsize=10)
    mappable = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(earliest, latest))
    fig.colorbar(mappable, ax=ax, label="plan time from the onset [s]")
    save(fig, directory, "fig7_speed_plans", formats)


def rider_response(directory, formats):
    table = rows(directory, "fig10_rider_response.csv")
    if not table:
        return
    setups = {}
    for r in table:
        setups.setdefault(r["setup"], []).append(r)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 7))
    for setup, series in setups.items():
        events = int(series[0]["events"])
        if events == 0:
            continue
        t = column(series, "time")
        colour = SETUP_COLOURS.get(setup, None)
        for ax, key in ((top, "throttle"), (bottom, "accel")):
            mean, std = column(series, key + "_mean"), column(series, key + "_std")
            line, = ax.plot(t, mean, color=colour, label="%s (N = %d)" % (setup, events))
            ax.fill_between(t, [m - d for m, d in zip(mean, std)],
                            [m + d for m, d in zip(mean, std)], color=line.get_color(),
                            alpha=0.2)
    for ax, label in ((top, "mean throttle [-]"), (bottom, "mean longitudinal\nacceleration [m/s²]")):
        ax.axvline(0.0, color="black", linewidth=0.8)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    bottom.set_xlabel("time from the warning onset [s]")
    top.set_title("Rider response to the warnings, per HMI setup (mean ± one standard deviation)",
                  fontsize=10)
    save(fig, directory, "fig10_rider_response", formats)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: aras_eval_plot.py DIR FORMAT[,FORMAT...]")
    directory, formats = sys.argv[1], sys.argv[2].split(",")
    info = {r["key"]: r["value"] for r in rows(directory, "figure_info.csv")}
    preview_manoeuvre(directory, formats, info)
    speed_plans(directory, formats, info)
    rider_response(directory, formats)


if __name__ == "__main__":
    main()
