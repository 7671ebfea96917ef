# Every notebook, executed and rendered: one rule; each model's rules file lists its
# notebooks in NOTEBOOKS with every file the notebook reads.  The images its markdown
# shows (embedded into the HTML, linked relative to the notebook's folder) are found
# in the notebook's text here, so no rules file lists them twice.
from gaitlab.core.notebook_html import image_paths


def _notebook_inputs(wildcards):
    files = dict(NOTEBOOKS[wildcards.name])
    folder = os.path.dirname(files["notebook"])
    with open(files["notebook"]) as f:
        files["images"] = [os.path.normpath(os.path.join(folder, p)) for p in image_paths(f.read())]
    return files


rule notebook:
    input:
        unpack(_notebook_inputs),
    output:
        ipynb="results/notebooks/{name}.ipynb",
        html="results/notebooks/{name}.html",
    wildcard_constraints:
        name="|".join(NOTEBOOKS),
    log:
        "logs/notebooks/{name}.log",
    benchmark:
        "results/benchmarks/notebooks/{name}.tsv"
    shell:
        "python -m gaitlab.core.notebook {input.notebook} {output.ipynb} {output.html} > {log} 2>&1"
