import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
t = [float(r['time']) for r in rows]
def col(name): return [float(r[name]) for r in rows]
w0, w1 = float(sys.argv[2]), float(sys.argv[3])
idx = [i for i, x in enumerate(t) if w0 <= x <= w1]
def stats(v):
    v = [v[i] for i in idx]; m = sum(v)/len(v)
    return m, math.sqrt(sum((x-m)**2 for x in v)/(len(v)-1)), min(v), max(v)
out = {}
for name in ['pressure_z5mm', 'pressure_z45mm', 'voidage_point0', 'bed_height', 'psi_m', 'granular_temperature_max', 'simple_iterations']:
    out[name] = dict(zip(['mean', 'sd', 'min', 'max'], stats(col(name))))
# dominant frequency of p45 by a plain DFT of the mean-removed, Hann-windowed series (check on cfddem's Welch)
p = [col('pressure_z45mm')[i] for i in idx]; n = len(p); m = sum(p)/n
dt = (t[idx[-1]] - t[idx[0]])/(n-1)
x = [(p[k]-m)*(0.5-0.5*math.cos(2*math.pi*k/n)) for k in range(n)]
best = (0, 0)
for j in range(1, n//2):
    re = sum(x[k]*math.cos(2*math.pi*j*k/n) for k in range(n)); im = sum(x[k]*math.sin(2*math.pi*j*k/n) for k in range(n))
    f = j/(n*dt)
    if 0.5 <= f <= 20 and re*re+im*im > best[1]: best = (f, re*re+im*im)
out['p45_dominant_frequency_hz'] = best[0]; out['frequency_resolution_hz'] = 1/(n*dt)
print(json.dumps(out, indent=1))
