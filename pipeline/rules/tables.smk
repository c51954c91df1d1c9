# One target per registry table (pipeline/registry.yaml): .md, .tex, .csv and its comparison.


def table_data(wildcards):
    """The dataset a registry table is built from."""
    if registry.entry(wildcards.table).get("dataset") == "interviews":
        return INTERVIEWS
    return "results/hrc/participant_measures.csv"


def table_dataset(wildcards):
    return registry.entry(wildcards.table).get("dataset", "measures")


rule table:
    input:
        data=table_data,
        reported=config["reported"],
        targets=[TARGETS] if TARGETS else [],
        code=CODE,
    output:
        md="reports/tables/{table}.md",
        tex="reports/tables/{table}.tex",
        csv="reports/tables/{table}.csv",
        comparison="reports/comparison/{table}.csv",
    params:
        python=PYTHON,
        alpha=config["analysis"]["alpha"],
        label=DATA_LABEL,
        targets=f"--targets {TARGETS}" if TARGETS else "",
        prefix=lambda wildcards: f"reports/tables/{wildcards.table}",
        dataset=table_dataset,
    conda:
        ENV,
    log:
        "logs/tables/{table}.log",
    shell:
        "{params.python} -m pipeline table --id {wildcards.table} --{params.dataset} {input.data}"
        " --reported {input.reported} --alpha {params.alpha} --data-label '{params.label}'"
        " {params.targets} --prefix {params.prefix} --comparison {output.comparison}"
        " 2> {log} || (cat {log} >&2; exit 1)"


rule ledger:
    input:
        reported=config["reported"],
        comparisons=expand("reports/comparison/{table}.csv", table=TABLES),
        code=CODE,
    output:
        csv="reports/ledger.csv",
        markdown="reports/ledger.md",
    params:
        python=PYTHON,
        label=DATA_LABEL,
    conda:
        ENV
    log:
        "logs/ledger.log",
    shell:
        "{params.python} -m pipeline ledger --reported {input.reported}"
        " --comparisons {input.comparisons} --data-label '{params.label}'"
        " --csv {output.csv} --markdown {output.markdown} 2> {log} || (cat {log} >&2; exit 1)"
