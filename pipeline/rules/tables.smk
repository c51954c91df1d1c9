# One target per registry table (pipeline/registry.yaml): .md, .tex, .csv and its comparison.


rule table:
    input:
        data=table_data,
        reported=config["reported"],
        targets=[TARGETS] if TARGETS else [],
        config="results/config.resolved.yaml",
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
        " --reported {input.reported} --alpha {params.alpha} --config {input.config}"
        " --data-label '{params.label}'"
        " {params.targets} --prefix {params.prefix} --comparison {output.comparison}"
        " 2> {log} || (cat {log} >&2; exit 1)"


rule figure:
    input:
        measures="results/hrc/participant_measures.csv",
        car="results/hrc/car_trials.csv",
        code=CODE,
    output:
        png="reports/figures/{figure}.png",
        pdf="reports/figures/{figure}.pdf",
    params:
        python=PYTHON,
        label=DATA_LABEL,
        prefix=lambda wildcards: f"reports/figures/{wildcards.figure}",
    conda:
        ENV
    log:
        "logs/figures/{figure}.log",
    shell:
        "{params.python} -m pipeline figure --id {wildcards.figure} --measures {input.measures}"
        " --car {input.car}"
        " --data-label '{params.label}' --prefix {params.prefix} 2> {log}"
        " || (cat {log} >&2; exit 1)"


rule ledger:
    input:
        reported=config["reported"],
        comparisons=expand("reports/comparison/{table}.csv", table=COMPARED_TABLES),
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


rule report:
    input:
        tables=TABLE_OUTPUTS + CHAPTER4_TABLES,
        figures=FIGURE_OUTPUTS,
        comparisons=expand("reports/comparison/{table}.csv", table=COMPARED_TABLES),
        ledger="reports/ledger.csv",
        chapter4_tables=CHAPTER4_REPORT_TABLES,
        chapter4_figures=CHAPTER4_REPORT_FIGURES,
        config="results/config.resolved.yaml",
        data=[HRC_CHARACTERS, HRC_QUESTIONNAIRE, INTERVIEWS, config["reported"]]
        + ([TARGETS] if TARGETS else []),
        code=CODE,
    output:
        "reports/report.html",
    params:
        python=PYTHON,
        label=DATA_LABEL,
        synthetic="--synthetic" if SYNTHETIC_HRC else "",
        project=PROJECT,
    conda:
        ENV
    log:
        "logs/report.log",
    shell:
        "{params.python} -m pipeline report --tables-dir reports/tables --figures-dir reports/figures"
        " --comparisons-dir reports/comparison --ledger {input.ledger} --config {input.config}"
        " --inputs {input.data} --data-label '{params.label}' {params.synthetic}"
        " --project {params.project} --chapter4-tables {input.chapter4_tables}"
        " --chapter4-figures {input.chapter4_figures}"
        " --out {output} 2> {log} || (cat {log} >&2; exit 1)"


rule manifest:
    input:
        TABLE_OUTPUTS,
        FIGURE_OUTPUTS,
        MOTION_OUTPUTS,
        CHAPTER4_OUTPUTS,
        ALL_MOTION_LOGS if SYNTHETIC_MOTION else [],
        expand("reports/comparison/{table}.csv", table=COMPARED_TABLES),
        "reports/ledger.csv",
        "reports/ledger.md",
        "reports/report.html",
    output:
        "reports/manifest.sha256",
    params:
        python=PYTHON,
    conda:
        ENV
    log:
        "logs/manifest.log",
    shell:
        "{params.python} -m pipeline fingerprint {input} --out {output} 2> {log}"
        " || (cat {log} >&2; exit 1)"
