"""The recommendation fragment of docs/evaluation.md (a mixin of scripts/report_prose.py's Report):
the parameters for a robot, each with the numbers that chose it."""
import os

from prose_common import HEADLINE_ROW, TIE, f2, four, fq, grid_mean, header_default, join_and, qs_of


class RecommendationProse:
    # -- recommendation
    def recommendation_values(self):
        if hasattr(self, "_rec"):
            return self._rec
        g = self.main_grid
        q = self.q
        qk = "fused:" + q
        by_theta = {t: grid_mean(g, qk, "acc", lambda k, t=t: k[3] == t) for t in sorted({k[3] for k in g})}
        theta = max(by_theta, key=by_theta.get)
        by_w = {w: grid_mean(g, qk, "acc", lambda k, w=w: k[6] == w) for w in sorted({k[6] for k in g}, key=int)}
        ws = sorted(by_w, key=int)
        window = ws[0] if all(by_w[ws[0]] >= by_w[w] - 0.01 for w in ws) else max(by_w, key=by_w.get)
        spread, means = self.prior_spread(g, qk)
        hdr = os.path.join(self.root, "include/reliability_fusion/fusion/fusion_parameters.h")
        default_prior = (header_default(hdr, "prior_mean"), header_default(hdr, "prior_std"))
        prior_key = next((p for p in means if default_prior[0] and default_prior[1] and
                          float(p[0]) == float(default_prior[0]) and float(p[1]) == float(default_prior[1])), None)
        if prior_key is None or spread > 0.01:
            prior_key = max(means, key=lambda p: means[p]["acc"])
        eps_main = float(self.epsilon or 1e-6)
        eps_acc = {eps_main: grid_mean(g, qk, "acc")}
        for e, eg in self.eps_runs.items():
            if qk in next(iter(eg.values())):
                eps_acc[float(e)] = grid_mean(eg, qk, "acc")
        best = max(eps_acc.values())
        epsilon = eps_main if eps_acc[eps_main] >= best - TIE else max(eps_acc, key=eps_acc.get)
        self._rec = dict(q=q, theta=theta, by_theta=by_theta, window=window, by_w=by_w, prior=prior_key,
                         prior_spread=spread, epsilon=epsilon, eps_acc=eps_acc)
        return self._rec

    def _rec_context(self):
        rec = self.recommendation_values()
        return rec, self.main_grid, self.real_grid, rec["q"], "fused:" + rec["q"]

    def recommendation(self):
        parts = [self.robot_recommendation(), self.rec_q(), self.rec_theta(), self.rec_window(), self.rec_prior(),
                 self.rec_epsilon(), self.rec_check()]
        return "\n".join(p for p in parts if p)

    def rec_q(self):
        rec, g, rg, q, qk = self._rec_context()
        qs = [x for x in qs_of(g) if float(x) > 0]
        acc = {x: grid_mean(g, "fused:" + x, "acc") for x in qs}
        racc = {x: grid_mean(rg, "fused:" + x, "acc") for x in qs_of(rg)}
        rspec = {x: grid_mean(rg, "fused:" + x, "spec") for x in qs_of(rg)}
        rbest = max((x for x in racc if float(x) > 0), key=racc.get)
        s = ("- **process_noise q = %s per fusion step** (at one step per camera frame, as here): the smallest q "
             "of the sweep whose %s grid accuracy is within %s of the best q > 0 (%s at q = %s; thesis mode %s). "
             "On the real vtest.avi trace its grid accuracy is %s (specificity %s) against %s (%s) in thesis mode "
             "and %s for max; the best q > 0 there is %s (%s)." % (
                 fq(q), self.main_label, TIE, f2(acc[q]), fq(q), f2(grid_mean(g, "fused:0", "acc")),
                 f2(racc[q]), f2(rspec[q]), f2(racc["0"]), f2(rspec["0"]), f2(grid_mean(rg, "max", "acc")),
                 fq(rbest), f2(racc[rbest])))
        if racc["0"] > racc[q] + TIE:
            s += (" Thesis mode (q = 0) is %s ahead in accuracy on this %d-frame trace, but it" % (
                f2(racc["0"] - racc[q]), self.frames))
        else:
            s += " Thesis mode (q = 0)"
        s += (" is not suitable for a robot that runs for minutes: its fused score becomes a "
              "cumulative average and reacts to a person appearing only after many seconds. q is per step: when "
              "the fusion timer runs much faster or slower than the camera, re-tune it with `evaluate`/`replay` on "
              "recorded scores, aiming at a prior memory of roughly 1-2 s (1 / sqrt(q P) steps).")
        return s

    def rec_theta(self):
        rec, g, rg, q, qk = self._rec_context()
        bt = rec["by_theta"]
        others = [t for t in bt if t != rec["theta"]]
        rt = {t: grid_mean(rg, qk, "acc", lambda k, t=t: k[3] == t) for t in bt}
        fmt = f2 if len({f2(v) for v in bt.values()}) == len(bt) else (lambda v: "%.3f" % v)
        s = ("- **threshold theta = %s**: the best %s grid accuracy with q = %s (%s, against %s)" % (
            rec["theta"], self.main_label, fq(q), fmt(bt[rec["theta"]]),
            join_and("%s at %s" % (fmt(bt[t]), t) for t in others)))
        rbest_t = max(rt, key=rt.get)
        s += ("; on the real trace %s (%s)" % (
            "it is the best too" if rbest_t == rec["theta"] else "theta = %s is better" % rbest_t,
            join_and("%s at %s" % (f2(rt[t]), t) for t in rt)))
        lo = [t for t in others if float(t) < float(rec["theta"])]
        hi = [t for t in others if float(t) > float(rec["theta"])]

        def m(t, k):
            return grid_mean(g, qk, k, lambda key, t=t: key[3] == t)

        trade = []
        for t in lo:
            if m(t, "rec") > m(rec["theta"], "rec") and m(t, "spec") < m(rec["theta"], "spec"):
                trade.append("%s trades specificity for recall" % t)
        for t in hi:
            if m(t, "rec") < m(rec["theta"], "rec") and m(t, "spec") > m(rec["theta"], "spec"):
                trade.append("%s recall for specificity" % t)
        if trade:
            s += "; " + ", ".join(trade)
        hdr = os.path.join(self.root, "include/reliability_fusion/fusion/fusion_parameters.h")
        slow, brake = header_default(hdr, "slow_threshold"), header_default(hdr, "brake_threshold")
        if slow and brake:
            s += (". For braking, the graded levels of thesis section 4.4 (the fusion's defaults slow %s, brake %s) "
                  "sit below theta and react earlier" % (slow, brake))
        return s + "."

    def rec_window(self):
        rec, g, rg, q, qk = self._rec_context()
        bw = rec["by_w"]
        ws = sorted(bw, key=int)
        if len(ws) > 1:
            w0, w1 = ws[0], ws[-1]

            def mw(w, k):
                return grid_mean(g, qk, k, lambda key, w=w: key[6] == w)

            s = ("- **window W = %s**: W = %s changes the %s grid's accuracy by %+.3f (recall %s -> %s, "
                 "specificity %s -> %s) and %s the window's delay; at 15-30 Hz W = %s is %.2f-%.2f s." % (
                     rec["window"], w1, self.main_label, mw(w1, "acc") - mw(w0, "acc"), f2(mw(w0, "rec")),
                     f2(mw(w1, "rec")), f2(mw(w0, "spec")), f2(mw(w1, "spec")),
                     "doubles" if int(w1) == 2 * int(w0) else "multiplies by %g" % (int(w1) / int(w0)),
                     rec["window"], int(rec["window"]) / 30.0, int(rec["window"]) / 15.0))
            return s
        return None

    def rec_prior(self):
        rec, g, rg, q, qk = self._rec_context()
        return ("- **prior (%s, %s)**: with q = %s the initial prior matters only for the first frames (the "
                   "three priors' %s grid means differ by at most %.3f in any metric)." % (
                       rec["prior"][0], rec["prior"][1], fq(q), self.main_label, rec["prior_spread"]))

    def rec_epsilon(self):
        rec, g, rg, q, qk = self._rec_context()
        ea = rec["eps_acc"]
        eps_main = float(self.epsilon or 1e-6)
        s = "- **epsilon %s**" % fq(rec["epsilon"])
        if len(ea) > 1:
            def me(e, k):
                if e == eps_main:
                    return grid_mean(g, qk, k)
                eg = self.eps_runs[next(x for x in self.eps_runs if float(x) == e)]
                return grid_mean(eg, qk, k)

            bits = []
            for e in sorted(ea):
                if e == eps_main:
                    continue
                if abs(me(e, "acc") - me(eps_main, "acc")) < TIE and abs(me(e, "rec") - me(eps_main, "rec")) < TIE:
                    bits.append("%s gives the same (accuracy %s)" % (fq(e), f2(me(e, "acc"))))
                else:
                    bits.append("%s: accuracy %s, recall %s, specificity %s" % (
                        fq(e), f2(me(e, "acc")), f2(me(e, "rec")), f2(me(e, "spec"))))
            s += (": on the %s grid with q = %s epsilon = %s has accuracy %s, recall %s, specificity %s; %s." % (
                self.main_label, fq(q), fq(eps_main), f2(me(eps_main, "acc")), f2(me(eps_main, "rec")),
                f2(me(eps_main, "spec")), "; ".join(bits)))
        s += (" Keep it small, and remember that a sensor stuck at a constant score (variance epsilon) gets a "
              "weight near 1, as the camera scorer's scores saturated at 1.0 do")
        base = next((v for v in self.variants if v["rule"] == "changepoint" and float(v["eps"]) == eps_main and
                     v["data"]), None)
        big = [v for v in self.variants if v["rule"] == "changepoint" and v["data"] and float(v["eps"]) > eps_main]
        if base and big:
            v = max(big, key=lambda v: float(v["eps"]))
            d0, d1 = base["data"], v["data"]
            qk0 = next(k for k in d0[HEADLINE_ROW] if k.startswith("fused:") and k != "fused:0")

            def mean(d, k):
                return sum(float(x[k]["acc_mean"]) for x in d.values()) / len(d)

            s += (": on the real trace epsilon = %s gives the headline cell %s (thesis mode; epsilon = %s: %s) "
                  "and the Table 2 rows a mean accuracy of %s with q = 0 and %s with q = %s (epsilon = %s: %s and "
                  "%s); see the real-trace section" % (
                      fq(v["eps"]), four(d1[HEADLINE_ROW]["fused:0"]), fq(base["eps"]),
                      four(d0[HEADLINE_ROW]["fused:0"]), f2(mean(d1, "fused:0")), f2(mean(d1, qk0)), fq(qk0[6:]),
                      fq(base["eps"]), f2(mean(d0, "fused:0")), f2(mean(d0, qk0))))
        return s + "."

    def rec_check(self):
        return ("- Check these on the robot's own scores: run the camera scorer on a real recording and pass it "
                   "with `--modality1` (as done here for vtest.avi; label its stable part with "
                   "`scripts/label_stable.py`), and use `replay` on recorded multi-modality scores.")


if __name__ == "__main__":
    print(__doc__.strip() + "\n\n(a module of scripts/report_prose.py, not a command)")
