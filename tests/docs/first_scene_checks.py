"""What docs/first-scene.md's commands must leave: the probes it describes, with the physics it
describes (run in the page's folder by run_page.py)."""
import csv
import math
import os
import sys

rows = list(csv.reader(open("runs/my_dam_break/probes.csv")))
header, body = rows[0], rows[1:]
failures = []
if header != ["step", "time [s]", "gauge_1 [m]", "gauge_2 [m]", "far_wall [Pa]", "surge [m]"]:
    failures.append("probes.csv header %s" % header)
column = {name: [(float(r[1]), float(r[k])) for r in body if r[k] != ""]
          for k, name in enumerate(header) if k >= 2}
# The surge reaches the far wall (0.6 m, to half a spacing) by the end.
surge_end = column["surge [m]"][-1][1]
if abs(surge_end - 0.6) > 0.0025:
    failures.append("the surge ends at %.4f m, not at the far wall" % surge_end)
# The second gauge is dry at the start and wet once the surge has passed it.
gauge_2 = column["gauge_2 [m]"]
if gauge_2[0][1] != 0.0 or max(v for _, v in gauge_2) < 0.005:
    failures.append("gauge_2 reads %.4f m at the start, %.4f m at most" %
                    (gauge_2[0][1], max(v for _, v in gauge_2)))
# The arrival times the page states: the first gauge wet at about 0.07 s, the second at about
# 0.16 s, the sensor loaded from about 0.3 s.
def first_wet(name):
    return next((t for t, v in column[name] if v > 0.002), math.inf)
if not 0.05 < first_wet("gauge_1 [m]") < 0.09 or not 0.13 < first_wet("gauge_2 [m]") < 0.19:
    failures.append("the gauges get wet at %.3f and %.3f s" %
                    (first_wet("gauge_1 [m]"), first_wet("gauge_2 [m]")))
arrival = next((t for t, v in sensor_values if not math.isnan(v)), math.inf) \
    if (sensor_values := column["far_wall [Pa]"]) else math.inf
if not 0.27 < arrival < 0.33:
    failures.append("the far-wall sensor reads first at %.3f s" % arrival)
# The far-wall sensor: empty (NaN) before the surge arrives, loaded after.
sensor = column["far_wall [Pa]"]
if not math.isnan(sensor[1][1]) or not max(v for _, v in sensor if not math.isnan(v)) > 100:
    failures.append("the far-wall sensor reads %s at the start" % sensor[1][1])
if not os.path.getsize("probes.png") > 10000:
    failures.append("probes.png is missing or empty")
for f in failures:
    print("first-scene:", f)
sys.exit(1 if failures else 0)
