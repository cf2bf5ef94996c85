"""Small inputs in the formats evaluate writes, for the tests of the report scripts."""
import os

EVAL_HEADER = ("section,row,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,positives,method,process_noise,"
               "seeds,acc_mean,acc_std,prec_mean,prec_std,rec_mean,rec_std,spec_mean,spec_std,tp_mean,fp_mean,"
               "tn_mean,fn_mean,thesis_acc,thesis_prec,thesis_rec,thesis_spec")


def eval_row(section, row, method, q, acc, prec, rec, spec, config=("1", "llll", "hhhh", "0.75", "0.50", "0.05", "5"),
             positives=260, thesis=("", "", "", ""), fp=0.0):
    cells = [section, str(row) if row else ""] + list(config) + [str(positives), method, q, "20"]
    for v in (acc, prec, rec, spec):
        cells += ["%.4f" % v, "0.0100"]
    cells += ["1.00", "%.2f" % fp, "1.00", "1.00"] + list(thesis)
    return ",".join(cells)


def write(path, lines):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path
