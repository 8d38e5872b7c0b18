#!/usr/bin/env python3
"""Writes the sensitivity variants of the default antenna used in docs/approximate-model.md and
docs/adjustment.md: each changes one physical cause, so that `rtb compare --config` / `rtb adjust --config`
show what that cause contributes. Input: the default description (`rtb config --print-default`).

Usage: build/bin/rtb config --print-default | scripts/make_sensitivity_variants.py OUTDIR
"""
import copy
import json
import os
import sys


def variants(base):
    def edit(f, note):
        d = copy.deepcopy(base)
        f(d)
        d["description"] = base["description"] + " Sensitivity variant: " + note
        return d

    def rigid_truss(d):
        m = d["beam_materials"]["m55j_box"]
        m["E_Pa"] *= 100
        m["G_Pa"] *= 100

    def stiff_stacks(d):
        d["piezo_stacks"]["pzt_stack"]["stiffness_N_per_m"] *= 100

    def no_core_shear(d):
        c = d["plate_materials"]["reflector_sandwich"]["core"]
        c["G_L_Pa"] *= 1000
        c["G_W_Pa"] *= 1000

    def day_mean(d):
        d["thermal"]["stress_free"] = "day_mean"

    def cte_matched(d):
        d["plate_materials"]["reflector_sandwich"]["face"]["cte_per_K"] = \
            d["beam_materials"]["m55j_box"]["cte_per_K"]

    def cte_matched_day_mean(d):
        cte_matched(d)
        day_mean(d)

    return {
        "rigid_truss": edit(rigid_truss, "truss E and G x 100 (truss flexibility removed)."),
        "stiff_stacks": edit(stiff_stacks, "stack stiffness K_T x 100 (actuator flexibility removed)."),
        "no_core_shear": edit(no_core_shear, "core shear moduli x 1000 (core shear removed)."),
        "day_mean": edit(day_mean, "stress-free at the orbit's daily mean temperature."),
        "cte_matched": edit(cte_matched, "face CTE set to the truss laminate's (only the CTE changed)."),
        "cte_matched_day_mean": edit(cte_matched_day_mean, "both of the above."),
    }


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    base = json.load(sys.stdin)
    for name, doc in variants(base).items():
        path = os.path.join(out, name + ".json")
        with open(path + ".tmp", "w") as f:
            json.dump(doc, f, indent=1)
            f.write("\n")
        os.replace(path + ".tmp", path)
        print(path)


if __name__ == "__main__":
    main()
