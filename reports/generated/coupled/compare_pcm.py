"""PCM against the exact void fraction over one statistics window (seed Figs. 2-3, solver/README.md section 7).

Usage: python3 compare_pcm.py PCM_SUMMARY.json EXACT_SUMMARY.json OUT.json
Reads the two runs' summary.json (cfddem's statistics over the window, one row per 1 ms of the
series) and writes chi = p_max,PCM / p_max,exact for the local pressure at 45 mm (the seed's
definition, probe point 0), for the cross-section average at 45 mm and for the largest cell
pressure, beside psi_m, the lowest cell eps before the clamp, the clamped cells, the SIMPLE
iterations and the wall time of each run.
"""
import json
import sys


def main():
    pcm, exact = (json.load(open(p)) for p in sys.argv[1:3])
    sp, se = pcm['statistics'], exact['statistics']
    if pcm['statistics_window'] != exact['statistics_window']:
        sys.exit(f"statistics windows differ: {pcm['statistics_window']} against {exact['statistics_window']}")

    def both(name, key):
        return {'pcm': sp[name][key], 'exact': se[name][key]}

    out = {
        'window_s': pcm['statistics_window'],
        'chi_local_45mm': sp['pressure_point0']['max'] / se['pressure_point0']['max'],
        'chi_cross_section_45mm': sp['pressure_z45mm']['max'] / se['pressure_z45mm']['max'],
        'chi_largest_cell': sp['max_pressure']['max'] / se['max_pressure']['max'],
        'local_pressure_45mm_max_pa': both('pressure_point0', 'max'),
        'pressure_45mm_max_pa': both('pressure_z45mm', 'max'),
        'pressure_45mm_mean_pa': both('pressure_z45mm', 'mean'),
        'pressure_45mm_sd_pa': both('pressure_z45mm', 'sd'),
        'pressure_5mm_mean_pa': both('pressure_z5mm', 'mean'),
        'pressure_5mm_max_pa': both('pressure_z5mm', 'max'),
        'largest_cell_pressure_max_pa': both('max_pressure', 'max'),
        'psi_m_max': both('psi_m', 'max'),
        'psi_m_mean': both('psi_m', 'mean'),
        'lowest_cell_eps_unclamped': both('min_void_fraction_unclamped', 'min'),
        'clamped_cells_max': both('clamped_cells', 'max'),
        'clamped_cells_mean': both('clamped_cells', 'mean'),
        'bed_height_mean_m': both('bed_height', 'mean'),
        'simple_iterations_per_step': {'pcm': pcm['simple_iterations_per_step'],
                                       'exact': exact['simple_iterations_per_step']},
        'unconverged_steps': {'pcm': pcm['unconverged_steps'], 'exact': exact['unconverged_steps']},
        'wall_seconds': {'pcm': pcm['wall_seconds'], 'exact': exact['wall_seconds']},
        'wall_seconds_by_part': {'pcm': pcm['wall_seconds_by_part'], 'exact': exact['wall_seconds_by_part']},
        'exact_cost_relative_to_pcm': exact['wall_seconds'] / pcm['wall_seconds'] - 1.0,
        'commits': {'pcm': pcm['commit'], 'exact': exact['commit']},
    }
    json.dump(out, open(sys.argv[3], 'w'), indent=1)
    print(json.dumps(out, indent=1))


if __name__ == '__main__':
    main()
