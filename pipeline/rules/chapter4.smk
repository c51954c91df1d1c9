# Chapter 4: fit the policy models to the individual experiment's logs, then Tables 4.1-4.2.


rule fit_policy:
    input:
        fit_input="results/motion/individual/fit_input.parquet",
        logs=motion_logs("individual"),
        config="results/config.resolved.yaml",
        code=CODE,
    output:
        fit="results/chapter4/{model}/fit.json",
        replay="results/chapter4/{model}/replay.parquet",
    params:
        python=PYTHON,
        logs=lambda wildcards, input: Path(input.logs[0]).parent,
        checkpoint=lambda wildcards: f"results/chapter4/{wildcards.model}/checkpoint.pkl",
    threads: 2
    conda:
        ENV
    log:
        "logs/fit_policy_{model}.log",
    shell:
        "{params.python} -m pipeline fit-policy --model {wildcards.model}"
        " --fit-input {input.fit_input} --logs {params.logs} --config {input.config}"
        " --workers {threads} --checkpoint {params.checkpoint}"
        " --out {output.fit} --replay {output.replay} 2> {log} || (cat {log} >&2; exit 1)"


rule fit_negotiation:
    input:
        fit_input="results/motion/dyadic/fit_input.parquet",
        logs=motion_logs("dyadic"),
        individual=lambda wildcards: (
            f"results/chapter4/{NEGOTIATION_MODEL[wildcards.dyadic_condition]}/fit.json"
        ),
        config="results/config.resolved.yaml",
        code=CODE,
    output:
        fit="results/chapter4/negotiation_{dyadic_condition}/fit.json",
        replay="results/chapter4/negotiation_{dyadic_condition}/replay.parquet",
    params:
        python=PYTHON,
        logs=lambda wildcards, input: Path(input.logs[0]).parent,
        checkpoint=lambda wildcards: (
            f"results/chapter4/negotiation_{wildcards.dyadic_condition}/checkpoint.pkl"
        ),
    threads: 2
    conda:
        ENV
    log:
        "logs/fit_negotiation_{dyadic_condition}.log",
    shell:
        "{params.python} -m pipeline fit-negotiation --condition {wildcards.dyadic_condition}"
        " --individual-fit {input.individual} --fit-input {input.fit_input}"
        " --logs {params.logs} --config {input.config} --workers {threads}"
        " --checkpoint {params.checkpoint} --out {output.fit} --replay {output.replay}"
        " 2> {log} || (cat {log} >&2; exit 1)"


rule chapter4_tables:
    input:
        fits=expand("results/chapter4/{model}/fit.json", model=CHAPTER4_MODELS),
        negotiation=expand(
            "results/chapter4/negotiation_{condition}/fit.json", condition=NEGOTIATION_MODEL
        ),
        dyadic=motion_logs("dyadic"),
        reported=config["reported"],
        code=CODE,
    output:
        CHAPTER4_TABLES,
        CHAPTER4_COMPARISONS,
    params:
        python=PYTHON,
        label=MOTION_LABEL,
        dyadic=lambda wildcards, input: Path(input.dyadic[0]).parent,
    conda:
        ENV
    log:
        "logs/chapter4_tables.log",
    shell:
        "{params.python} -m pipeline chapter4-tables --fits {input.fits}"
        " --negotiation-fits {input.negotiation} --dyadic-logs {params.dyadic}"
        " --reported {input.reported} --data-label '{params.label}' --tables-dir reports/tables"
        " --comparisons-dir reports/comparison 2> {log}"
        " || (cat {log} >&2; exit 1)"


rule chapter4_figures:
    input:
        individual_fit_input="results/motion/individual/fit_input.parquet",
        individual_logs=motion_logs("individual"),
        dyadic_fit_input="results/motion/dyadic/fit_input.parquet",
        dyadic_logs=motion_logs("dyadic"),
        distance="results/chapter4/distance/fit.json",
        negotiation="results/chapter4/negotiation_distance/fit.json",
        config="results/config.resolved.yaml",
        code=CODE,
    output:
        CHAPTER4_FIGURES,
    params:
        python=PYTHON,
        label=MOTION_LABEL,
        individual=lambda wildcards, input: Path(input.individual_logs[0]).parent,
        dyadic=lambda wildcards, input: Path(input.dyadic_logs[0]).parent,
    conda:
        ENV
    log:
        "logs/chapter4_figures.log",
    shell:
        "{params.python} -m pipeline chapter4-figures"
        " --individual-fit-input {input.individual_fit_input} --individual-logs {params.individual}"
        " --dyadic-fit-input {input.dyadic_fit_input} --dyadic-logs {params.dyadic}"
        " --distance-fit {input.distance} --negotiation-fit {input.negotiation}"
        " --config {input.config} --data-label '{params.label}' --figures-dir reports/figures"
        " 2> {log} || (cat {log} >&2; exit 1)"
