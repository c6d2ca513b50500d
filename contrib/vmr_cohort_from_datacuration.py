#!/usr/bin/python3
"""Convert StanfordCBCL/DataCuration's stored 3D outlet results to Kessel's vmr-cohort layout.

usage: vmr_cohort_from_datacuration.py DATACURATION_DIR OUTPUT_DIR

DATACURATION_DIR is a checkout of https://github.com/StanfordCBCL/DataCuration (a directory holding
database/). For every model with stored results (database/bc_flow/<model>.npy) and boundary
conditions (database/parameters.npy, entry not None) this writes, as in data/vmr-cohort/README.md:

  <model>_caps.csv  time,Q_<cap>,p_<cap>,... (caps in svSolver face-id order, inflow first; values
                    as stored: flow cm^3/s, inflow negative; cap-averaged pressure dyn/cm^2; '%.8g')
  <model>_bc.json   geometry, period_s (params sim_period), category (deliverable_category), units
                    (model_units), source, and the blocks "rcr" {cap: svSolver RCR dict as stored},
                    "resistance" {cap: {R, Po}}, "coronary" {cap: {Ra1, Ra2, Rv1, Ca, Cc, P_v, t, Pim}}
                    (q/p/b coefficients converted as DataCuration's common.coronary_sv_to_oned does).

Parameters are stored in CGS already; nothing is rescaled. Models without parameters are skipped,
coronary caps without a stored Pim table get no t/Pim (both reported on stderr). Licence: DataCuration states none; the data are the Vascular Model
Repository's, under its terms (see data/vmr-cohort/LICENSE: keep the notice, acknowledge the VMR).
Needs numpy only.
"""
import json
import os
import sys

import numpy as np


def coronary_sv_to_oned(bc):
    """DataCuration common.coronary_sv_to_oned (H. J. Kim et al. 2010), verbatim formulas."""
    p1, p2, q0, q1, q2, b1 = (bc['p1'], bc['p2'], bc['q0'], bc['q1'], bc['q2'], bc['b1'])
    Ra = q2 / p2
    Ra_micro = (p1 ** 2 * q2 ** 2 - 2 * p1 * p2 * q1 * q2 + p2 ** 2 * q1 ** 2) / (
            p2 * (- q2 * p1 ** 2 + q1 * p1 * p2 - q0 * p2 ** 2 + q2 * p2))
    Ca = -p2 ** 2 / (p1 * q2 - p2 * q1)
    Cim = (- q2 * p1 ** 2 + q1 * p1 * p2 - q0 * p2 ** 2 + q2 * p2) ** 2 / ((p1 * q2 - p2 * q1) * (
            p1 ** 2 * q0 * q2 - p1 * p2 * q0 * q1 - p1 * q1 * q2 + p2 ** 2 * q0 ** 2 - 2 * p2 * q0 * q2
            + p2 * q1 ** 2 + q2 ** 2))
    Rv = -(p1 ** 2 * q0 * q2 - p1 * p2 * q0 * q1 - p1 * q1 * q2 + p2 ** 2 * q0 ** 2 - 2 * p2 * q0 * q2
           + p2 * q1 ** 2 + q2 ** 2) / (- q2 * p1 ** 2 + q1 * p1 * p2 - q0 * p2 ** 2 + q2 * p2)
    res = [p1 - (Ra_micro * Ca + Rv * (Ca + Cim)), p2 - (Ca * Cim * Ra_micro * Rv),
           q0 - (Ra + Ra_micro + Rv), q1 - (Ra * Ca * (Ra_micro + Rv) + Cim * (Ra + Ra_micro) * Rv),
           q2 - (Ca * Cim * Ra * Ra_micro * Rv), b1 - (Cim * Rv)]
    assert np.max(np.abs(res)) < 1e-5, 'SV coronary constants inconsistent'
    return {'Ra1': Ra, 'Ra2': Ra_micro, 'Rv1': Rv, 'Ca': Ca, 'Cc': Cim, 'P_v': 0.0}


def convert(geo, prm, flow, out):
    caps = sorted((c for c, i in prm['preid'].items() if i > 0), key=lambda c: prm['preid'][c])
    cols, names = [flow['time']], ['time']
    for c in caps:
        j = int(prm['preid'][c]) - 1
        cols += [flow['velocity'][:, j], flow['pressure'][:, j]]
        names += ['Q_' + c, 'p_' + c]
    np.savetxt(os.path.join(out, geo + '_caps.csv'), np.column_stack(cols), fmt='%.8g', delimiter=',',
               header=','.join(names), comments='')
    pa = prm['params']
    bc = {'geometry': geo, 'period_s': float(pa['sim_period']), 'category': pa['deliverable_category'],
          'units': pa['model_units'],
          'source': 'StanfordCBCL/DataCuration database/parameters.npy + database/bc_flow/%s.npy' % geo}
    for kind in ['rcr', 'resistance', 'coronary']:
        block = {}
        for c in caps:
            if prm['bc_type'].get(c) != kind:
                continue
            b = prm['bc'][c]
            if kind == 'coronary':
                block[c] = coronary_sv_to_oned(b)
                if b['Pim'] in prm['coronary']:
                    pim = np.asarray(prm['coronary'][b['Pim']])
                    block[c].update(t=pim[:, 0].tolist(), Pim=pim[:, 1].tolist())
                else:  # e.g. 0108_0001: no tables stored (DataCuration's check_bc skips these caps)
                    print('%s %s: intramyocardial pressure %s not stored; t/Pim omitted'
                          % (geo, c, b['Pim']), file=sys.stderr)
            else:
                block[c] = {k: float(v) for k, v in b.items()}
        if block:
            bc[kind] = block
    with open(os.path.join(out, geo + '_bc.json'), 'w') as f:
        json.dump(bc, f, indent=1)


def main():
    if len(sys.argv) != 3:
        sys.exit('usage: vmr_cohort_from_datacuration.py DATACURATION_DIR OUTPUT_DIR')
    db = os.path.join(sys.argv[1], 'database')
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    params = np.load(os.path.join(db, 'parameters.npy'), allow_pickle=True).item()
    n = 0
    for fn in sorted(os.listdir(os.path.join(db, 'bc_flow'))):
        geo = fn[:-4]
        if not fn.endswith('.npy'):
            continue
        if params.get(geo) is None:
            print('skipped %s: stored results but no boundary conditions in parameters.npy' % geo,
                  file=sys.stderr)
            continue
        flow = np.load(os.path.join(db, 'bc_flow', fn), allow_pickle=True).item()
        convert(geo, params[geo], flow, out)
        n += 1
    print('%d models written to %s' % (n, out))


if __name__ == '__main__':
    main()
