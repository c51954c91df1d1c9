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


rule chapter4_tables:
    input:
        fits=expand("results/chapter4/{model}/fit.json", model=CHAPTER4_MODELS),
        code=CODE,
    output:
        CHAPTER4_TABLES,
    params:
        python=PYTHON,
        label=MOTION_LABEL,
    conda:
        ENV
    log:
        "logs/chapter4_tables.log",
    shell:
        "{params.python} -m pipeline chapter4-tables --fits {input.fits}"
        " --data-label '{params.label}' --tables-dir reports/tables 2> {log}"
        " || (cat {log} >&2; exit 1)"
