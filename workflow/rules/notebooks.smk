# Every notebook, executed and rendered: one rule; each model's rules file lists its
# notebooks in NOTEBOOKS with every file the notebook reads.


rule notebook:
    input:
        unpack(lambda w: NOTEBOOKS[w.name]),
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
