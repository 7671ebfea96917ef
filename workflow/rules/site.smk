# The offline site (results/site/): the reader's front door to every claim, figure,
# notebook, erratum and FMU, and a screenshot of its landing page taken offline in
# headless Chromium.  Needs each model's TARGETS (its rules file).
import glob
import os
import re
import shutil

SITE_PAPERS = report_papers()  # the models with a claims file
# what each paper's pages show: its figures and executed notebooks, as the model's rules list them
SITE_PAPER_FILES = [f for m in SITE_PAPERS for f in TARGETS[m] if f.startswith("figures/") or f.endswith(".ipynb")]
# the landing page's screenshot needs Debian's chromium (scripts/install_browser.sh); without it the
# pipeline completes without the screenshot, unless GAITLAB_REQUIRE_BROWSER=1 (CI) makes it required
SITE_BROWSER = bool(shutil.which("chromium") or os.path.exists("/usr/bin/chromium")
                    or os.environ.get("GAITLAB_REQUIRE_BROWSER") == "1")


rule site:
    input:
        claims=expand("claims/{m}.yaml", m=SITE_PAPERS),
        captions=expand("claims/captions/{m}.yaml", m=SITE_PAPERS),
        values=expand("results/{m}/claims_values.json", m=SITE_PAPERS),
        configs=expand("config/{m}.yaml", m=SITE_PAPERS),
        schemas=expand("workflow/schemas/{m}.schema.yaml", m=SITE_PAPERS),
        papers=SITE_PAPER_FILES,
        fmu="fmu/README.md",
        start_values=HOPPER_SSV,  # the hopper's gait start values, listed on the FMU page
        lock="environment.lock",
        defaults=sorted(glob.glob("src/gaitlab/*/parameters.yaml")),
        code=gaitlab_sources("core", "site") + sorted(glob.glob("src/gaitlab/site/*/*")) + ["src/gaitlab/site/about.md"],
    output:
        directory("results/site"),
    log:
        "logs/site/site.log",
    benchmark:
        "results/benchmarks/site/site.tsv"
    params:
        papers=" ".join(f"--paper {m}" for m in SITE_PAPERS),
    shell:
        "python -m gaitlab.site build --root . {params.papers} --out {output} > {log} 2>&1"


rule site_screenshot:
    input:
        site="results/site",
        code=gaitlab_sources("site", "models"),  # the command line checks papers against the registry
    output:
        "results/report/site_landing.png",
    log:
        "logs/site/site_screenshot.log",
    shell:
        "python -m gaitlab.site screenshot {input.site}/index.html {output} > {log} 2>&1"


# Snakemake's own report (--report): every figure with the paper's caption and a link to its page of the site.
# The report shows rule outputs, so each figure is copied by a rule of its own; the caption's math is made plain
# text, since the report's RST is rendered without MathJax.
import yaml as _yaml

SITE_CAPTIONS = {m: _yaml.safe_load(open(f"claims/captions/{m}.yaml")) or {} for m in SITE_PAPERS}
SITE_TITLES = {m: _yaml.safe_load(open(f"claims/{m}.yaml"))["paper"]["title"] for m in SITE_PAPERS}


def _plain(tex: str) -> str:
    return re.sub(r"\\(?=[A-Za-z])", "", tex).replace("$", "").replace("{", "").replace("}", "")


def site_figure_file(model: str, stem: str) -> str:
    return f"figures/{model}/{SITE_CAPTIONS[model][stem].get('file', stem + '.png')}"


rule site_report_figure:
    input:
        lambda w: site_figure_file(w.model, w.stem),
    output:
        report("results/report/figures/{model}/{stem}.{ext}", caption="../report/site_figure.rst",
               category="{model}", labels={"figure": "{stem}"}),
    wildcard_constraints:
        ext="png|gif",
    params:
        title=lambda w: SITE_CAPTIONS[w.model][w.stem]["title"],
        caption=lambda w: _plain(SITE_CAPTIONS[w.model][w.stem]["caption"]),
        paper=lambda w: SITE_TITLES[w.model],
        page=lambda w: f"../site/{w.model}/figures/{w.stem}.html",
    shell:
        "cp {input} {output}"


SITE_REPORT_FIGURES = [f"results/report/figures/{m}/{s}.{site_figure_file(m, s).rsplit('.', 1)[1]}"
                       for m in SITE_PAPERS for s in SITE_CAPTIONS.get(m, {})]

SITE_TARGETS = ["results/site", *(["results/report/site_landing.png"] if SITE_BROWSER else []), *SITE_REPORT_FIGURES]
