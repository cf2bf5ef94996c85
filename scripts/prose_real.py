"""The real-trace fragments of docs/evaluation.md (a mixin of scripts/report_prose.py's Report):
modality 1 replaced by the camera scorer's trace of vtest.avi. Every number is computed from the run's
outputs."""
import os
import re
from collections import defaultdict

from prose_common import (HEADLINE_ROW, TIE, avi_info, blocks, change, claim_counts, consistently_failures,
                          f2, first_seed_trace, four, fp_runs, fq, frames_range, grid_mean, header_default,
                          help_defaults, holds, join_and, label_stable, low_variance_windows, md_rows, md_section,
                          qs_of, rise_frame, rows_list, sha256, span, thesis4, where_in_tracks)


class RealTraceProse:
    def real_summary(self):
        t2 = self.real_t2[HEADLINE_ROW]
        me, mx, av = t2["fused:0"], t2["max"], t2["average"]
        syn = self.main_t2[HEADLINE_ROW]["fused:0"]
        n_hold = sum(holds(c[4]) for c in self.real_claims)
        n_hold_main = sum(holds(c[4]) for c in self.main_claims)
        c3 = self.claim(self.real_claims, "Higher precision and specificity")
        c3m = self.claim(self.main_claims, "Higher precision and specificity")
        spec = self.claim(self.real_claims, "Specificity against max")
        best = max((("the method", me), ("max", mx), ("the average", av)), key=lambda x: float(x[1]["acc_mean"]))
        s = ("- **On a real modality-1 trace %d of the thesis' %d checked claims hold, at least in direction or "
             "partly, in thesis mode (%s trace: %d)** (section \"A real modality-1 trace\"): with the camera scorer's scores "
             "for vtest.avi (frames 0-%d, stable part from frame %d by a least-squares change point), the method "
             "in thesis mode has Acc / Prec / Rec / Spec %s in the headline cell, against max's %s and the "
             "average's %s (thesis %s, %s trace %s); the best accuracy there is %s's." % (
                 n_hold, len(self.real_claims), self.main_label, n_hold_main, self.frames - 1, self.stable,
                 four(me), four(mx), four(av), thesis4(me), self.main_label, four(syn), best[0]))
        if spec:
            s += " Specificity against max: %s (%s; thesis %s)." % (spec[2], spec[4], spec[1])
        if c3:
            b, n = claim_counts(c3[2])
            bm, _ = claim_counts(c3m[2]) if c3m else (None, None)
            s += (" \"Higher precision and specificity than both baselines in high-variance conditions\" holds in "
                  "%s of %s configurations (%s: %s)." % (b, n, self.main_label, bm))
        mech = self.mechanism()
        if mech:
            nfp, runs = fp_runs(mech["trace"], float(me["theta"]))
            s += (" The method's false positives in that cell (first seed): %s" % (
                "%d, %s" % (nfp, join_and(frames_range(a, b) for a, b in runs)) if nfp else "none"))
            if mech["rise"] is not None and runs and runs[-1][0] == mech["rise"]:
                s += "; its fused score rises over theta at frame %d" % mech["rise"]
                if mech["lowvar"] == mech["rise"]:
                    s += (", where the first window of W = %s consecutive scores with a variance below epsilon "
                          "(saturated scores) ends," % me["window"])
                s += " and with q = 0 the accumulated precision keeps it there to the end"
            s += "."
        acc = self.variant_accuracies()
        if acc:
            lo, hi = min(a[1] for a in acc), max(a[1] for a in acc)
            s += (" Over the labellings of the stable part compared below, the method's mean accuracy over the "
                  "Table 2 rows is %s (max's: %s)." % (span(lo, hi), span(min(a[4] for a in acc),
                                                                           max(a[4] for a in acc))))
        return s

    # -- the real trace
    def mechanism(self):
        """Row 7, first seed, thesis mode: where the fused score rises for good, and the first
        low-variance window of modality 1."""
        r = self.real_t2[HEADLINE_ROW]["fused:0"]
        tr = first_seed_trace(self.a["traces"], r)
        if tr is None:
            return None
        theta, w = float(r["theta"]), int(r["window"])
        low = low_variance_windows(self.detected, self.score, w, float(self.epsilon or 1e-6), self.frames)
        return dict(rise=rise_frame(tr, theta), lowvar=low[0] if low else None, trace=tr)

    def simulated_means(self):
        """{(pattern, level): mu} from evaluate's configuration table ('p = 1: mu (l, m, h) = (...)')."""
        for r in md_rows(md_section(self.a["real_md"], "configuration")):
            if r[0] == "Simulated modality":
                out = {}
                for p, vals in re.findall(r"p = (\d): mu(?: \(l, m, h\))? = \(([^)]*)\)", r[1]):
                    for level, v in zip("lmh", vals.split(",")):
                        out[(p, level)] = float(v)
                return out
        return {}

    def variant_accuracies(self):
        """[(rule, ours q0, ours q, average, max, start)] of the variants with epsilon = the run's."""
        out = []
        for v in self.variants:
            if v["data"] is None or float(v["eps"]) != float(self.epsilon or 1e-6):
                continue
            d = v["data"]
            qk = next(k for k in d[HEADLINE_ROW] if k.startswith("fused:") and k != "fused:0")

            def mean(k):
                return sum(float(x[k]["acc_mean"]) for x in d.values()) / len(d)

            out.append((v["rule"], mean("fused:0"), mean(qk), mean("average"), mean("max"), v["start"]))
        return out

    def real_intro(self):
        a = self.a
        recorded = a.get("scorer_recorded")
        rec_text = open(recorded).read() if recorded and os.path.exists(recorded) else ""
        cur_text = open(a["scorer_help"]).read() if a.get("scorer_help") and os.path.exists(a["scorer_help"]) else ""
        settings = help_defaults(rec_text or cur_text)
        out = []
        info = avi_info(a["video"])
        vid = ("%d frames of %dx%d at %g frames/s (AVI header)" % info) if info else "(video not readable here)"
        out.append(
            "The same experiment with modality 1 replaced by a real trace: `score_video` (the project's camera "
            "scorer, with its default options, table below) on Debian's `%s` (%s): %s from a fixed camera "
            "looking down on a paved path between lawns, with pedestrians walking both ways (an outdoor scene, "
            "not a hall). Its CSV, %d rows (sha256 `%s`), is cached in [real_trace_vtest.csv](real_trace_vtest.csv) "
            "(`RESCORE=1 scripts/evaluate-report` reruns the scorer); `evaluate` uses frames 0-%d, the first %d "
            "frames, as it does with any trace; every other option is the default (%d seeds of the simulated "
            "modality, so the spreads come from the simulated modality only). All results: "
            "[evaluation_real.csv](evaluation_real.csv)." % (
                a["video"], a.get("video_version", "?"), vid, self.trace_rows, sha256(a["trace"])[:12],
                self.frames - 1, self.frames, self.seeds))
        out.append("")
        if settings:
            src = ("recorded in [real_trace_vtest.scorer.txt](real_trace_vtest.scorer.txt) when the trace was "
                   "scored" if rec_text else "printed by the current `score_video --help`; the settings the cached "
                   "trace was scored with were not recorded")
            out.append("The scorer's defaults (%s):" % src)
            out.append("")
            out.append("| Option | Default | Meaning (`score_video --help`) |")
            out.append("|---|---|---|")
            for o, v, m in settings:
                out.append("| `%s` | %s | %s |" % (o, v, m))
            hdr = os.path.join(self.root, "include/reliability_fusion/camera/person_detector.h")
            whole, region = header_default(hdr, "hit_threshold"), header_default(hdr, "region_hit_threshold")
            if whole is not None and region is not None:
                out.append("| (not an option) | %s / %s | HOG SVM margin floor on the whole frame / inside the "
                           "search region around the tracked person (`person_detector.h` at generation time) |"
                           % (whole, region))
            if rec_text and cur_text and help_defaults(cur_text) != settings:
                cur = dict((o, v) for o, v, _ in help_defaults(cur_text))
                diff = ["`%s` %s -> %s" % (o, v, cur.get(o, "(gone)")) for o, v, _ in settings if cur.get(o) != v]
                out.append("")
                out.append("> **Warning: the current `score_video` has other defaults than the one that scored "
                           "the cached trace** (%s): rerun with `RESCORE=1`." % (", ".join(diff) or "options changed"))
        else:
            out.append("(The scorer's settings are not available: neither a recorded nor a current "
                       "`score_video --help`.)")
        return "\n".join(out)

    def real_observed(self):
        path = self.a["observations"]
        rel = os.path.relpath(path, os.path.join(self.root, "docs"))
        try:
            b, checksum = blocks(path)
        except OSError:
            return "(No observations of the trace by eye: `%s` is missing.)" % rel
        cur = sha256(self.a["trace"])
        out = []
        if checksum != cur:
            out.append("> **Warning: the observations below were made on another version of the trace** (sha256 "
                       "`%s`; the cached trace's is `%s`). They are probably stale: look at the frames with the "
                       "trace's boxes drawn again and update [%s](%s)." % ((checksum or "none")[:12], cur[:12], rel,
                                                                          rel))
            out.append("")
        out.append("Observed by eye on frames with the trace's boxes drawn (trace sha256 `%s`, kept in "
                   "[%s](%s); not generated): %s" % ((checksum or "none")[:12], rel, rel, b.get("tracks", "")))
        self.scene = b.get("scene", "")
        self.scene_ok = checksum == cur
        return "\n".join(out)

    def real_stable(self):
        rules = dict((name, t) for name, _, (t, _, _) in label_stable.rules(self.detected, self.score))
        used = rules["changepoint"]
        out = ["**The stable part.** `evaluate` takes one stable part, frames >= FRAME (the thesis' shape: "
               "unstable, then stable). `scripts/label_stable.py` sets FRAME to the least-squares single mean "
               "shift of x_t (the score, 0 when nothing is detected) over frames 0-%d: the frame that splits the "
               "trace into the two segments with the smallest sum of squared deviations from their own means. "
               "The rule has no parameter; it gives frame %s." % (self.frames - 1, used)]
        parts = []
        for name in ("detected", "high"):
            t = rules.get(name)
            if t is None or used is None:
                parts.append("`%s` finds none" % name)
            elif t == used:
                parts.append("`%s` gives the same frame" % name)
            else:
                parts.append("`%s` gives frame %d (%d %s)" % (name, t, abs(t - used),
                                                             "earlier" if t < used else "later"))
        out.append("The same change point on an indicator instead of the score: %s." % "; ".join(parts))
        parts = []
        for name in ("window30", "window60"):
            t = rules.get(name)
            parts.append("`%s` picks %s" % (name, "no frame" if t is None else "frame %d, %s" % (
                t, where_in_tracks(self.tracks, t))))
        out.append("Window rules are listed for comparison: %s." % "; ".join(parts))
        return " ".join(out)

    def real_window(self):
        total = self.trace_rows
        n = self.frames
        d, s, _ = label_stable.load(self.a["trace"], total)
        starts = list(range(0, total - n + 1, 50))
        if starts and starts[-1] != total - n:
            starts.append(total - n)
        res = []
        for st in starts:
            t, before, after = label_stable.change_point(s[st:st + n])
            res.append((st, st + t, after > before))
        rises = [r for r in res if r[2]]
        later = [k for k in label_stable.tracks(d, s, label_stable.load(self.a["trace"], total)[2]) if k["end"] >= n]
        out = ("The window is frames 0-%d, the first %d frames, as `evaluate` takes them from any trace; the trace "
               "has %d frames. " % (n - 1, n, total))
        if later:
            out += ("After frame %d the trace goes on with %s (`label_stable.py --describe --frames %d`). " % (
                n - 1, join_and("the track %d-%d (%d detections)" % (k["start"], k["end"], k["n"]) for k in later),
                total))
        out += ("Of the %d-frame windows starting at %s, the change point is a rise in %d (%s)" % (
            n, join_and(str(r[0]) for r in res), len(rises),
            ", ".join("start %d: frame %d" % (r[0], r[1]) for r in rises) or "none"))
        drops = [r for r in res if not r[2]]
        if drops:
            out += " and a drop in %d (%s)" % (len(drops), ", ".join("start %d" % r[0] for r in drops))
        return out + "."

    def real_shows(self):
        return "\n".join([self.shows_headline(), self.shows_decisions(), self.shows_why(), self.shows_ground_truth(),
                          self.shows_process_noise()])

    def _headline_methods(self):
        t2 = self.real_t2
        return (t2,) + tuple(t2[HEADLINE_ROW][k] for k in ("fused:0", "fused:" + self.q_eval, "max", "average"))

    def shows_headline(self):
        t2, me, mq, mx, av = self._headline_methods()
        syn = self.main_t2[HEADLINE_ROW]
        spec = self.claim(self.real_claims, "Specificity against max")
        prec = self.claim(self.real_claims, "Precision against average")
        c3 = self.claim(self.real_claims, "Higher precision and specificity")
        c3m = self.claim(self.main_claims, "Higher precision and specificity")
        best = max((("the method in thesis mode", me), ("max", mx), ("the average", av)),
                   key=lambda x: float(x[1]["acc_mean"]))
        s = ("1. **The headline cell (row %d).** Acc / Prec / Rec / Spec: the method in thesis mode %s, with q = %s "
             "%s, max %s, average %s; the thesis has %s for the method and %s for max, the %s trace %s and %s. "
             "The best accuracy in the cell: %s." % (
                 HEADLINE_ROW, four(me), fq(self.q_eval), four(mq), four(mx), four(av), thesis4(me), thesis4(mx),
                 self.main_label, four(syn["fused:0"]), four(syn["max"]), best[0]))
        if spec and prec:
            s += (" The two headline claims: specificity against max (%s: %s; thesis %s), precision against "
                  "average (%s: %s; thesis %s)." % (spec[2], spec[4], spec[1], prec[2], prec[4], prec[1]))
        if c3:
            b, n = claim_counts(c3[2])
            bq, _ = claim_counts(c3[3])
            bm, _ = claim_counts(c3m[2]) if c3m else (None, None)
            s += (" \"Higher precision and specificity than both baselines in high-variance conditions\" holds in "
                  "%s of %s configurations in thesis mode and %s with q = %s (%s trace: %s of %s)." % (
                      b, n, bq, fq(self.q_eval), self.main_label, bm, n))
            fails = consistently_failures(self.real_grid, "fused:0")
            if fails and len(fails) == n - b:
                nspec = sum(1 for f in fails if f[2])
                nprec = sum(1 for f in fails if f[1])
                lose_to_avg = sum(1 for f in fails if f[2] and float(f[3]["spec_mean"]) <
                                  float(self.real_grid[f[0]]["average"]["spec_mean"]) - TIE)
                s += (" Of the %d failures, %s on specificity (%s against the average baseline, "
                      "whose mean specificity over the failures is %s against the method's %s) and %d on "
                      "precision." % (
                          len(fails), "all are" if nspec == len(fails) else "%d are" % nspec,
                          "all" if lose_to_avg == nspec else "%d of them" % lose_to_avg,
                          f2(sum(float(self.real_grid[f[0]]["average"]["spec_mean"]) for f in fails) / len(fails)),
                          f2(sum(float(f[3]["spec_mean"]) for f in fails) / len(fails)), nprec))
        return s

    def shows_decisions(self):
        t2, me, _, _, _ = self._headline_methods()
        # 2: where the method's decisions change (first seed), by row
        groups = defaultdict(list)
        for row, v in sorted(t2.items()):
            tr = first_seed_trace(self.a["traces"], v["fused:0"])
            rf = rise_frame(tr, float(v["fused:0"]["theta"]))
            groups[rf].append(row)
        recs = [float(v["fused:0"]["rec_mean"]) for v in t2.values()]
        specs = [(float(v["fused:0"]["spec_mean"]), row) for row, v in t2.items()]
        n_rec1 = sum(1 for r in recs if r >= 0.995)
        parts = []
        for rf, rows in sorted(groups.items(), key=lambda kv: (kv[0] is None, kv[0] or 0)):
            if rf is None:
                parts.append("%s end below theta" % rows_list(rows))
            elif rf <= 1:
                parts.append("in %s it is at or above theta from the first frames on" % rows_list(rows))
            else:
                parts.append("in %s from frame %d (%s)" % (rows_list(rows), rf, where_in_tracks(self.tracks, rf)))
        lead = ("the fused score of every readable row stays at or above theta from some frame to the end of "
                "the run" if None not in groups else "the fused score of a row either stays at or above theta from "
                "some frame to the end of the run or ends below theta")
        s = ("2. **When the method decides \"person\" (Fig. 9).** In thesis mode (first seed) %s: %s. Over the "
             "seeds its recall is 1.00 in %d of the %d rows (lowest %s) and its specificity %s-%s (%s in row %d)." % (
                 lead, "; ".join(parts), n_rec1, len(recs), f2(min(recs)), f2(min(specs)[0]), f2(max(specs)[0]),
                 f2(float(me["spec_mean"])), HEADLINE_ROW))
        early = sorted(groups.get(0, []) + groups.get(1, []))
        mu = self.simulated_means()
        if early and mu:
            first = [(r, mu.get((t2[r]["fused:0"]["pattern"], t2[r]["fused:0"]["mu_s"][0])),
                      float(t2[r]["fused:0"]["theta"])) for r in early]
            if all(m is not None and m >= th for _, m, th in first):
                bymu = defaultdict(set)
                for _, m, th in first:
                    bymu[m].add(th)
                s += (" In the rows that are high from the start (%s) the simulated modality's first phase, "
                      "negative in the ground truth, alone has a mean at or above theta (%s)." % (
                          rows_list(early), "; ".join("mu = %g, theta %s" % (m, " or ".join(
                              "%g" % t for t in sorted(ths))) for m, ths in sorted(bymu.items()))))
        return s

    def shows_why(self):
        t2, me, _, mx, _ = self._headline_methods()
        # 3: why: saturation and the part before the stable part
        mech = self.mechanism()
        n = self.frames
        sat = [t for t in range(n) if self.detected[t] and self.score[t] > 0.9999]
        sat_before = [t for t in sat if t < self.stable]
        ws = sorted({int(v["fused:0"]["window"]) for v in t2.values()})
        low = [(w, low_variance_windows(self.detected, self.score, w, float(self.epsilon or 1e-6), n)) for w in ws]
        prior_prec = 1.0 / float(me["prior_std"]) ** 2
        eps = float(self.epsilon or 1e-6)
        before = range(self.stable)
        det = sum(1 for t in before if self.detected[t])
        high = sum(1 for t in before if self.detected[t] and self.score[t] >= float(me["theta"]))
        mean_det = sum(self.score[t] for t in before if self.detected[t]) / det if det else 0.0
        saturated = bool(sat) and any(lst for _, lst in low)
        not_low = high >= 0.1 * max(1, self.stable)
        s = ("3. **Why: the real scores %s, and they are %s before the stable part.** (a) %d scores of frames "
             "0-%d are above 0.9999 (%d before frame %d%s)." % (
                 "saturate" if saturated else "hardly saturate", "not low" if not_low else "low",
                 len(sat), n - 1, len(sat_before), self.stable,
                 (": " + ", ".join(str(t) for t in sat_before)) if 0 < len(sat_before) <= 8 else ""))
        if saturated:
            s += (" A window of W such scores has a variance below epsilon = %s, so its precision is about "
                  "1 / epsilon, %g times the prior's (%g). The first window of W consecutive detected scores with a "
                  "variance below epsilon ends %s." % (
                      fq(eps), 1.0 / eps / prior_prec, prior_prec,
                      join_and("%s with W = %d (%d such windows in frames 0-%d)" % (
                          "at frame %d" % lst[0] if lst else "nowhere", w, len(lst), n - 1) for w, lst in low)))
        if mech and mech["rise"] is not None and mech["rise"] < self.stable:
            gap_end = next((t for t in range(mech["rise"], n) if t >= self.stable), None)
            gap = [t for t in range(mech["rise"], self.stable) if not self.detected[t]]
            s += (" In row %d the thesis-mode fused score rises over theta at frame %d%s and, with q = 0, the "
                  "accumulated precision keeps it there to the end%s." % (
                      HEADLINE_ROW, mech["rise"],
                      " (the end of that first W = %s window)" % me["window"] if mech["lowvar"] == mech["rise"]
                      else "",
                      ", through the %d frames without a detection between it and the stable part" % len(gap)
                      if gap and gap_end is not None else ""))
        s += (" (b) Modality 1 is detected in %d%% of frames 0-%d with a mean score of %s when detected, %d of "
              "those frames at or above theta = %s. Max decides \"person\" in all of them: its mean of %.1f false "
              "positives in row %d (of %d negative frames) %s." % (
                  round(100.0 * det / max(1, self.stable)), self.stable - 1, f2(mean_det), high, me["theta"],
                  float(mx["fp_mean"]), HEADLINE_ROW, float(mx["fp_mean"]) + float(mx["tn_mean"]),
                  "are those frames" if abs(float(mx["fp_mean"]) - high) <= 0.05 * max(1, high) + 1 else
                  "compare with these %d frames" % high))
        s += " The method in thesis mode has %.1f" % float(me["fp_mean"])
        if mech:
            nfp, runs = fp_runs(mech["trace"], float(me["theta"]))
            s += (" (first seed: %d, %s)" % (nfp, join_and(frames_range(a, b) for a, b in runs))
                  if nfp else " (first seed: none)")
        s += "."
        return s

    def shows_ground_truth(self):
        # 4: the ground truth and the labelling
        acc = self.variant_accuracies()
        s = ("4. **The ground truth decides part of the comparison.** The specification's ground truth makes "
             "every frame before the stable part negative.")
        if getattr(self, "scene", ""):
            s += (" " if self.scene_ok else " (**Observed on another version of the trace**, see the warning "
                  "above:) ") + self.scene
        if acc:
            cells = []
            for rule, o0, oq, a, m, start in acc:
                d = next(v["data"] for v in self.variants if v["rule"] == rule and float(v["eps"]) ==
                         float(self.epsilon or 1e-6))
                cells.append("`%s` (from frame %s): %s in row %d and %s over the rows (max %s and %s)" % (
                    rule, start, f2(float(d[HEADLINE_ROW]["fused:0"]["acc_mean"])), HEADLINE_ROW, f2(o0),
                    f2(float(d[HEADLINE_ROW]["max"]["acc_mean"])), f2(m)))
            spread = max(a[1] for a in acc) - min(a[1] for a in acc)
            margin = min(a[1] - max(a[3], a[4]) for a in acc)
            s += (" The method's accuracy in thesis mode by labelling rule: %s. The labelling moves its mean "
                  "accuracy by %s; %s." % (
                      "; ".join(cells), f2(spread),
                      "its margin over the better baseline is at least %s for every rule" % f2(margin)
                      if margin >= 0 else "for at least one rule it is %s below the better baseline" % f2(-margin)))
            if margin >= 0:
                s += (" With this trace the comparison of the methods does not depend on where the stable part "
                      "is taken to begin%s." % (", only the numbers do" if spread >= 0.01 else ""))
            else:
                s += " With this trace where the stable part begins decides which method looks better."
        return s

    def shows_process_noise(self):
        # 5: process noise and epsilon on the real trace
        g = self.real_grid
        qs = qs_of(g)
        acc_q = [(q, grid_mean(g, "fused:" + q, "acc"), grid_mean(g, "fused:" + q, "rec"),
                  grid_mean(g, "fused:" + q, "spec")) for q in qs]
        bestq = max(acc_q, key=lambda x: x[1])
        mxa, mxs = grid_mean(g, "max", "acc"), grid_mean(g, "max", "spec")
        ava = grid_mean(g, "average", "acc")
        first, last = acc_q[0], acc_q[-1]
        rq = next(x for x in acc_q if x[0] == self.q)
        above = [x[0] for x in acc_q if x[1] > mxa]
        vs_max = ("above max's at every q" if len(above) == len(acc_q) else "below max's at every q" if not above
                  else "above max's only at q = %s" % join_and(fq(x) for x in above))
        s = ("5. **Process noise and epsilon on the real trace.** Over its grid, from q = 0 to q = %s the "
             "method's specificity %s, its recall %s and its accuracy %s; the best accuracy is at q = %s (%s), "
             "the recommended q = %s (from the %s grid) gives %s; max has %s (specificity %s), the average %s. "
             "The method's grid accuracy is %s." % (
                 fq(last[0]), change(first[3], last[3]), change(first[2], last[2]), change(first[1], last[1]),
                 fq(bestq[0]), f2(bestq[1]), fq(self.q), self.main_label, f2(rq[1]), f2(mxa), f2(mxs), f2(ava),
                 vs_max))
        base = next((v for v in self.variants if v["rule"] == "changepoint" and
                     float(v["eps"]) == float(self.epsilon or 1e-6) and v["data"]), None)
        bigger = [v for v in self.variants if v["rule"] == "changepoint" and v["data"] and
                  float(v["eps"]) > float(self.epsilon or 1e-6)]
        if base and bigger:
            def meanacc(d):
                return sum(float(x["fused:0"]["acc_mean"]) for x in d.values()) / len(d)

            bits = []
            for v in bigger:
                d = v["data"]
                drop = [row for row in sorted(d) if float(d[row]["fused:0"]["acc_mean"]) <
                        float(base["data"][row]["fused:0"]["acc_mean"]) - 0.05]
                bits.append("epsilon = %s: row %d %s, mean accuracy over the rows %s%s" % (
                    fq(v["eps"]), HEADLINE_ROW, four(d[HEADLINE_ROW]["fused:0"]),
                    change(meanacc(base["data"]), meanacc(d)),
                    "; accuracy down by more than 0.05 in %s (sigma_s %s)" % (
                        rows_list(drop), join_and(sorted({d[r]["fused:0"]["sigma_s"] for r in drop})))
                    if drop else ""))
            s += (" A larger epsilon caps the weight of a saturated window (thesis mode, stable part by the "
                  "change point, Acc / Prec / Rec / Spec; epsilon = %s: row %d %s): %s." % (
                      fq(base["eps"]), HEADLINE_ROW, four(base["data"][HEADLINE_ROW]["fused:0"]), "; ".join(bits)))
        return s


if __name__ == "__main__":
    print(__doc__.strip() + "\n\n(a module of scripts/report_prose.py, not a command)")
