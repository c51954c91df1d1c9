# One target per registry exhibit of the generic rules (pipeline/registry.yaml), then the
# ledger, the report and the manifest.


rule table:
    input:
        data=exhibit_data,
        reported=config["reported"],
        targets=[TARGETS] if TARGETS else [],
    output:
        md="reports/tables/{table}.md",
        tex="reports/tables/{table}.tex",
        csv="reports/tables/{table}.csv",
        comparison="reports/comparison/{table}.csv",
    params:
        registry=lambda w: helpers.registry_entries(exhibit=w.table),
        alpha=config["analysis"]["alpha"],
        options=lambda wildcards: json.dumps(
            registry.run_options(registry.entry(wildcards.table), config), sort_keys=True
        ),
        label=exhibit_label,
        targets=f"--targets {TARGETS}" if TARGETS else "",
        simulated=f"--simulated {SIMULATED}" if SIMULATED else "",
        prefix=lambda wildcards: f"reports/tables/{wildcards.table}",
        inputs=HRC_DIGEST,
        code=code("table"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/tables/{table}.log",
    shell:
        "python -m pipeline table --id {wildcards.table} --data {input.data}"
        " --reported {input.reported} --alpha {params.alpha} --options {params.options:q}"
        " --data-label {params.label:q} {params.targets} {params.simulated} --prefix {params.prefix}"
        " --comparison {output.comparison} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule figure:
    input:
        data=exhibit_data,
    output:
        png="reports/figures/{figure}.png",
        pdf="reports/figures/{figure}.pdf",
    params:
        registry=lambda w: helpers.registry_entries(exhibit=w.figure),
        label=exhibit_label,
        prefix=lambda wildcards: f"reports/figures/{wildcards.figure}",
        inputs=HRC_DIGEST,
        code=code("figure"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/figures/{figure}.log",
    shell:
        "python -m pipeline figure --id {wildcards.figure} --data {input.data}"
        " --data-label {params.label:q} --prefix {params.prefix} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule ledger:
    input:
        reported=config["reported"],
        comparisons=COMPARISONS,
        claims=config["claims"],
        effects="reports/tables/table_closed_loop_effects.csv",
    output:
        csv="reports/ledger.csv",
        claims="reports/claims.csv",
        markdown="reports/ledger.md",
    params:
        label=DATA_LABEL,
        alpha=config["analysis"]["alpha"],
        real=" --real-comparisons " + " ".join(REAL_COMPARISONS) if REAL_COMPARISONS else "",
        code=code("ledger"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/ledger.log",
    shell:
        "python -m pipeline ledger --reported {input.reported} --comparisons {input.comparisons}"
        " --claims {input.claims} --effects {input.effects} --alpha {params.alpha}{params.real}"
        " --data-label {params.label:q} --csv {output.csv} --claims-csv {output.claims}"
        " --markdown {output.markdown} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule report:
    input:
        exhibits=EXHIBIT_OUTPUTS,
        ledger="reports/ledger.csv",
        claims="reports/claims.csv",
        sources=[HRC_SOURCES, *MOTION_SOURCES],
        reference=[config["reported"], *([TARGETS] if TARGETS else [])],
    output:
        "reports/report.html",
    params:
        registry=helpers.registry_entries(),  # every caption and title on the page
        label=DATA_LABEL,
        config=json.dumps(config),  # the whole config, shown as the run's provenance
        inputs=HRC_DIGEST + MOTION_DIGEST,
        code=code("report"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/report.log",
    shell:
        "python -m pipeline report --tables-dir reports/tables --figures-dir reports/figures"
        " --comparisons-dir reports/comparison --ledger {input.ledger} --claims {input.claims}"
        " --config {params.config:q}"
        " --sources {input.sources} --reference {input.reference} --data-label {params.label:q}"
        " --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule manifest:
    input:
        EXHIBIT_OUTPUTS,
        FIT_INPUTS,
        FITS,
        ANN_RUNS,
        ALL_RAW_MOTION_LOGS if SYNTHETIC_MOTION else [],
        "reports/ledger.csv",
        "reports/claims.csv",
        "reports/ledger.md",
        "reports/report.html",
    output:
        "reports/manifest.sha256",
    params:
        code=code("tools"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/manifest.log",
    shell:
        "python -m pipeline manifest {input} --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"
