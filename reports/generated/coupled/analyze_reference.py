"""Spectra of a reference-bed run against the experiment (van Wachem et al. 2001, digitised).

Usage: python3 analyze_reference.py SERIES.csv T0 T1 VALIDATION_DIR OUT_PREFIX
Writes OUT_PREFIX_spectra.json (dominant frequencies, SDs) and OUT_PREFIX_psd.csv (f, PSD of
cfddem's p at 45 mm by Welch, and of the experiment's trace, each normalised to its own peak).
The window statistics themselves are cfddem's (summary.json); this script only adds spectra,
computed as cfddem's studies do (studies/signal/welch_spectrum.hpp: three half-overlapping
Hann segments of half the window) so that the report can be checked without the C++ code.
"""
import csv
import json
import math
import sys


def read(path, tcol, vcol):
    rows = list(csv.DictReader(open(path)))
    return [float(r[tcol]) for r in rows], [float(r[vcol]) for r in rows]


def resample(t, v, rate):
    """Linear interpolation onto a uniform grid (the digitised trace is not uniform)."""
    out, j, n = [], 0, int((t[-1] - t[0]) * rate) + 1
    for k in range(n):
        x = t[0] + k / rate
        while j + 2 < len(t) and t[j + 1] < x:
            j += 1
        w = (x - t[j]) / (t[j + 1] - t[j])
        out.append(v[j] * (1 - w) + v[j + 1] * w)
    return out


def welch(v, rate, fmax=20.0):
    """One-sided PSD, Hann, segments of n/2 with 50 % overlap, bins up to fmax."""
    n = len(v) // 2
    hann = [0.5 - 0.5 * math.cos(2 * math.pi * k / n) for k in range(n)]
    norm = rate * sum(h * h for h in hann)
    starts = list(range(0, len(v) - n + 1, n // 2))
    bins = int(fmax * n / rate) + 1
    density = [0.0] * bins
    for s in starts:
        seg = v[s:s + n]
        m = sum(seg) / n
        x = [(seg[k] - m) * hann[k] for k in range(n)]
        for j in range(1, bins):
            re = sum(x[k] * math.cos(2 * math.pi * j * k / n) for k in range(n))
            im = sum(x[k] * math.sin(2 * math.pi * j * k / n) for k in range(n))
            density[j] += 2 * (re * re + im * im) / norm / len(starts)
    return [j * rate / n for j in range(bins)], density, rate / n


def peak(freq, density, fmin=0.5):
    j = max((i for i in range(1, len(freq) - 1) if freq[i] >= fmin), key=lambda i: density[i])
    a, b, c = (math.log(max(density[i], 1e-300)) for i in (j - 1, j, j + 1))
    shift = 0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c != 0 else 0.0
    return freq[j] + shift * (freq[1] - freq[0])


def sd(v):
    m = sum(v) / len(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))


def main():
    series, t0, t1, vdir, prefix = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
    t, p = read(series, 'time', 'pressure_z45mm')
    window = [x for s, x in zip(t, p) if t0 <= s <= t1]
    rate = (len(window) - 1) / (t1 - t0)
    f, d, res = welch(window, rate)
    te, pe = read(vdir + '/relative_pressure.csv', 't', 'p')
    exp = resample(te, pe, 1000.0)
    fe, de, rese = welch(exp, 1000.0)
    fp, dp = read(vdir + '/psd.csv', 'f', 'PSD')
    out = {
        'window_s': [t0, t1], 'samples': len(window), 'sample_rate_hz': rate,
        'cfddem': {'p45_sd_pa': sd(window), 'p45_dominant_frequency_hz': peak(f, d), 'resolution_hz': res},
        'experiment': {'p45_sd_pa': sd(exp), 'trace_dominant_frequency_hz': peak(fe, de), 'trace_resolution_hz': rese,
                       'published_psd_peak_hz': fp[max(range(len(dp)), key=lambda i: dp[i])]},
    }
    json.dump(out, open(prefix + '_spectra.json', 'w'), indent=1)
    print(json.dumps(out, indent=1))
    top, tope = max(d[1:]), max(de[1:])
    with open(prefix + '_psd.csv', 'w') as fh:
        fh.write('f_cfddem,psd_cfddem_normalised,f_experiment_trace,psd_experiment_trace_normalised\n')
        for i in range(1, max(len(f), len(fe))):
            a = f'{f[i]:.4f},{d[i] / top:.6g}' if i < len(f) else ','
            b = f'{fe[i]:.4f},{de[i] / tope:.6g}' if i < len(fe) else ','
            fh.write(a + ',' + b + '\n')


if __name__ == '__main__':
    main()
