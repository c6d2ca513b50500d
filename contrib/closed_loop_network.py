#!/usr/bin/python3
"""A closed-loop 0D network in CGS around a 3D model, for Kessel's
`Navier-Stokes / Closed loop` (doc/threed.md).

It starts from svZeroDSolver's decomposed four-chamber heart
(tests/lumped/svzerod_cases/closedLoopHeart_singleVessel_decomposed.json:
RA -> TV -> RV -> PV -> pulmonary RC -> LA -> MV -> LV -> AV -> aortic
capacitor -> aorta -> systemic Rp C, Rd -> RA, in mmHg, mL and s), cuts the
aorta out and puts the 3D model in its place: the coupling block `heart`
(location outlet) drains the aortic capacitor into the 3D inlet, and one
coupling block per 3D outlet (location inlet, named after the cap) feeds a
systemic branch, Rp C then Rd, that returns to the right atrium. The
systemic bed is split over the outlets by their flow shares: branch i has
R_i = R / share_i and C_i = C share_i, so the bed's total resistance and
compliance are the original's. Every value is converted to CGS (1 mmHg =
1333.22 dyn/cm^2; volumes in mL = cm^3 stay).

usage: closed_loop_network.py OUTPUT.json CAP:SHARE [CAP:SHARE ...]
       [--source FILE.json] [--points N]
"""
import argparse
import json
import os

MMHG = 1333.22  # dyn/cm^2
HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "..", "tests", "lumped", "svzerod_cases",
                      "closedLoopHeart_singleVessel_decomposed.json")

# Per element type: which values carry pressure in the numerator (x MMHG)
# or in the denominator (/ MMHG); the rest are volumes, times or pure
# numbers.
PRESSURE_TIMES = {"R_poiseuille", "L", "stenosis_coefficient", "Rpd", "Emax",
                  "Emin", "Impedance", "Kxp", "Rmin", "Rmax"}
PRESSURE_OVER = {"C", "Cp", "Steepness"}


def to_cgs(values):
    out = {}
    for key, value in values.items():
        if key in PRESSURE_TIMES:
            out[key] = value * MMHG
        elif key in PRESSURE_OVER:
            out[key] = value / MMHG
        else:
            out[key] = value
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output")
    parser.add_argument("outlets", nargs="+", help="CAP:SHARE")
    parser.add_argument("--source", default=SOURCE)
    parser.add_argument("--points", type=int, default=0,
                        help="time points per cycle (0: the source's)")
    args = parser.parse_args()
    shares = []
    for entry in args.outlets:
        cap, share = entry.split(":")
        shares.append((cap, float(share)))
    total = sum(s for _, s in shares)
    if abs(total - 1.) > 1e-9:
        raise SystemExit("the flow shares add up to %g, not 1" % total)

    model = json.load(open(args.source))
    vessels = {v["vessel_name"]: v for v in model["vessels"]}
    rp = vessels["sys_Rp"]["zero_d_element_values"]
    rd = vessels["sys_Rd"]["zero_d_element_values"]
    out = {
        "description": {
            "description of test case":
                "Closed loop around a 3D model, CGS, made by Kessel's "
                "contrib/closed_loop_network.py from svZeroDSolver's "
                "closedLoopHeart_singleVessel_decomposed (BSD licence, "
                "tests/lumped/svzerod_cases/LICENSE.svZeroDSolver): its "
                "aorta replaced by the 3D model, its systemic bed split "
                "over the outlets " +
                ", ".join("%s %g" % s for s in shares) + "."},
        "simulation_parameters": dict(model["simulation_parameters"]),
        "boundary_conditions": [],
        "chambers": [], "valves": [], "vessels": [], "junctions": []}
    sim = out["simulation_parameters"]
    sim["number_of_cardiac_cycles"] = 1
    if args.points:
        sim["number_of_time_pts_per_cardiac_cycle"] = args.points
    sim["absolute_tolerance"] = 1e-8 * MMHG
    for chamber in model["chambers"]:
        c = dict(chamber)
        c.pop("_comment_", None)
        c["values"] = to_cgs(chamber["values"])
        out["chambers"].append(c)
    for valve in model["valves"]:
        v = dict(valve)
        v.pop("_comment_", None)
        v["params"] = to_cgs(valve["params"])
        out["valves"].append(v)
    next_id = 0
    for name in ("pul_vessel", "aortic_cap"):
        v = dict(vessels[name])
        v.pop("_comment_", None)
        v["vessel_id"] = next_id
        v["zero_d_element_values"] = to_cgs(v["zero_d_element_values"])
        out["vessels"].append(v)
        next_id += 1
    returns = []
    for cap, share in shares:
        for part, values in (("Rp", {"R_poiseuille": rp["R_poiseuille"] /
                                     share, "C": rp["C"] * share}),
                             ("Rd", {"R_poiseuille": rd["R_poiseuille"] /
                                     share})):
            out["vessels"].append({
                "vessel_name": "%s_%s" % (cap, part), "vessel_id": next_id,
                "vessel_length": 10.0, "zero_d_element_type": "BloodVessel",
                "zero_d_element_values": to_cgs(values)})
            next_id += 1
        out["junctions"].append({
            "junction_name": "J_%s" % cap, "junction_type": "NORMAL_JUNCTION",
            "inlet_blocks": ["%s_Rp" % cap], "outlet_blocks": ["%s_Rd" % cap]})
        returns.append("%s_Rd" % cap)
    out["junctions"].append({"junction_name": "J_pul",
                             "junction_type": "NORMAL_JUNCTION",
                             "inlet_blocks": ["pul_vessel"],
                             "outlet_blocks": ["LA"]})
    out["junctions"].append({"junction_name": "J_return",
                             "junction_type": "NORMAL_JUNCTION",
                             "inlet_blocks": returns,
                             "outlet_blocks": ["RA"]})
    period = sim["cardiac_period"]
    table = {"t": [0.0, period], "Q": [0.0, 0.0]}
    coupling = [{"name": "heart", "type": "FLOW", "location": "outlet",
                 "connected_block": "aortic_cap", "values": table}]
    for cap, _ in shares:
        coupling.append({"name": cap, "type": "FLOW", "location": "inlet",
                         "connected_block": "%s_Rp" % cap, "values": table})
    out["external_solver_coupling_blocks"] = coupling
    out["initial_condition"] = dict(model["initial_condition"])
    with open(args.output, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
