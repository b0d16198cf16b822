# Medians and ranges of run_ab.sh records: python3 summarize.py OUT_DIR
import json,glob,sys,statistics as st,collections
d=collections.defaultdict(list)
for f in glob.glob(sys.argv[1]+'/*.json'):
    rec,rest=f.split('/')[-1].split('_',1)
    b=rest.rsplit('_r',1)[0]
    for r in json.load(open(f)):
        d[(rec,r['threads'],b)].append((r['wall_seconds_per_simulated_second'],r['gas'],r['simple_iterations_per_step']))
for k in sorted(d):
    w=[x[0] for x in d[k]]; g=[x[1] for x in d[k]]
    print(k, 'wall med %.1f (%.1f-%.1f) gas med %.1f it %.2f n=%d'%(st.median(w),min(w),max(w),st.median(g),d[k][0][2],len(w)))
