# Runs every fault of the sweep spec in both modes with the default log and checks that every
# log column and every summary metric is finite (the `faults` ones: the run's own reaction).
import csv, json, math, os, re, subprocess, sys
wt = '.'
spec = open('dev/campaigns/fault_sweep.yaml').read()
faults = re.findall(r'^    - "(\[.*\])"$', spec, re.M)
bad = 0
for i, f in enumerate(faults):
    for mode in ('impedance', 'position'):
        out = f'/tmp/fault_sweep_runs/{i}_{mode}'
        r = subprocess.run([wt + '/build/apps/orbitank', 'run', f'point_to_point/{mode}', '--set',
                            f'faults={f}', '--no-plots', '-q', '-o', out], capture_output=True, text=True)
        run = f'{out}/point_to_point/{mode}'
        rows = list(csv.reader(open(run + '/timeseries.csv')))
        head, data = rows[0], rows[1:]
        nonfinite = sorted({head[j] for row in data for j, c in enumerate(row)
                            if c != '' and not math.isfinite(float(c))})
        empty = sum(1 for row in data for c in row if c == '')
        s = json.load(open(run + '/summary.json'))
        m = s['metrics']
        badm = [k for k, v in m.items() if isinstance(v, float) and not math.isfinite(v)]
        ok = not nonfinite and not empty and len(data) > 600
        bad += 0 if ok else 1
        print(f"{i:2d} {mode:9s} rc={r.returncode} rows={len(data)} status={s.get('status')} "
              f"pass={s.get('passed')} e_max={m.get('max_position_error', float('nan'))*1e3:.2f}mm "
              f"du={m.get('max_torque_jump', float('nan')):.2f} nonfinite_cols={nonfinite} "
              f"empty={empty} nonfinite_metrics={badm} {f}")
print('runs with a problem:', bad)
