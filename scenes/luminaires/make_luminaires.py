#!/usr/bin/env python3
"""Writes the synthetic photometric files of this folder (made up for luxbound's tests and
demo, not measurements of any product): a recessed LED panel (IES LM-63-2002, quadrant
symmetry), a downlight (EULUMDAT, rotational symmetry, comma decimals) and a wall-washer
(IES LM-63-1995, bilateral symmetry about C0-C180, throwing towards C0)."""
import math

def fmt(v):
    return ("%.1f" % v)

def panel():
    gammas = list(range(0, 91, 5))
    planes = [0, 22.5, 45, 67.5, 90]
    lines = ["IESNA:LM-63-2002", "[TEST] synthetic, luxbound project", "[MANUFAC] none (synthetic)",
             "[LUMCAT] LB-PANEL-600", "[LUMINAIRE] recessed LED panel 600 x 600 (synthetic)",
             "[LAMP] LED module, absolute photometry", "TILT=NONE",
             "1 -1 1 %d %d 1 2 0.60 0.60 0.00" % (len(gammas), len(planes)), "1.0 1.0 34",
             " ".join(str(g) for g in gammas), " ".join(str(c) for c in planes)]
    for c in planes:
        # Slightly wider across the panel's length (C0) than across it (C90); a soft cut-off.
        k = 1.0 + 0.4 * math.sin(math.radians(c)) ** 2
        row = [1150 * math.cos(math.radians(g)) ** k * (1 if g < 85 else (90 - g) / 5)
               for g in gammas]
        lines.append(" ".join(fmt(v) for v in row))
    return "\r\n".join(lines) + "\r\n"

def downlight():
    mc, ng = 24, 19
    gammas = [5.0 * i for i in range(ng)]
    cd_klm = [986 * math.exp(-(g / 30) ** 2) for g in gammas]
    l = ["luxbound synthetic photometry", "1", "1", str(mc), "15", str(ng), "5",
         "synthetic", "LB-DOWN-150 downlight (synthetic)", "LB-DOWN-150", "down.ldt", "2026-12-22",
         "150", "0", "90", "120", "0", "5", "5", "5", "5", "100", "85,2", "1", "0", "1", "1",
         "LED", "2000", "3000", "80", "19"]
    l += ["0,5"] * 10
    l += [str(15 * i) for i in range(mc)]
    l += [("%g" % g).replace(".", ",") for g in gammas]
    l += [("%.1f" % v).replace(".", ",") for v in cd_klm]
    return "\r\n".join(l) + "\r\n"

def wall_washer():
    gammas = list(range(0, 91, 5))
    planes = list(range(0, 181, 15))
    lines = ["IESNA:LM-63-1995", "[TEST] synthetic, luxbound project", "[MANUFAC] none (synthetic)",
             "[LUMINAIRE] asymmetric wall-washer (synthetic)", "TILT=NONE",
             "1 1500 1 %d %d 1 2 0.20 0.20 0.05" % (len(gammas), len(planes)), "1.0 1.0 18",
             " ".join(str(g) for g in gammas), " ".join(str(c) for c in planes)]
    for c in planes:
        toward = (0.3 + 0.7 * ((1 + math.cos(math.radians(c))) / 2) ** 2)
        row = [700 * toward * (math.exp(-((g - 40) / 18) ** 2) + 0.25 * math.cos(math.radians(g)))
               for g in gammas]
        row[-1] = 0.0
        lines.append(" ".join(fmt(v) for v in row))
    return "\r\n".join(lines) + "\r\n"

for name, text in [("recessed-panel.ies", panel()), ("downlight.ldt", downlight()),
                   ("wall-washer.ies", wall_washer())]:
    with open(name, "w", newline="") as f:
        f.write(text)
