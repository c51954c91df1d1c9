# Motion logs of the human-human experiments (Chapter 4): the synthetic cohort (default),
# the fitting input (validated, downsampled, labelled), the cohort summary and sanity figures.
wildcard_constraints:
    experiment="|".join(MOTION_EXPERIMENTS),
    condition="|".join(MOTION_CONDITIONS),
    model="|".join(CHAPTER4_MODELS),
    dyadic_condition="|".join(NEGOTIATION_MODEL),


if SYNTHETIC_MOTION:

    rule synthetic_motion:
        input:
            config="results/config.resolved.yaml",
            code=CODE,
        output:
            [f"data/raw/synthetic/motion/{{experiment}}/{t}.parquet" for t in MOTION_TABLES],
        params:
            python=PYTHON,
            seed=SEED,
            out_dir=lambda wildcards: f"data/raw/synthetic/motion/{wildcards.experiment}",
        conda:
            ENV
        log:
            "logs/synthetic_motion_{experiment}.log",
        shell:
            "{params.python} -m pipeline synthesise-motion --experiment {wildcards.experiment}"
            " --config {input.config} --seed {params.seed} --out-dir {params.out_dir}"
            " 2> {log} || (cat {log} >&2; exit 1)"


rule motion_fit_input:
    input:
        logs=lambda wildcards: motion_logs(wildcards.experiment),
        code=CODE,
    output:
        "results/motion/{experiment}/fit_input.parquet",
    params:
        python=PYTHON,
        logs=lambda wildcards: MOTION_DIRS[wildcards.experiment],
        factor=config["motion"]["downsample"],
    conda:
        ENV
    log:
        "logs/motion_fit_input_{experiment}.log",
    shell:
        "{params.python} -m pipeline motion-fit-input --logs {params.logs}"
        " --factor {params.factor} --out {output} 2> {log} || (cat {log} >&2; exit 1)"


rule motion_summary:
    input:
        logs=ALL_MOTION_LOGS,
        code=CODE,
    output:
        [f"reports/tables/table_motion_{t}.{x}" for t in ("cohort", "demographics")
         for x in ("md", "tex", "csv")],
    params:
        python=PYTHON,
        dirs=" ".join(f"--{e} {d}" for e, d in MOTION_DIRS.items()),
        label=MOTION_LABEL,
    conda:
        ENV
    log:
        "logs/motion_summary.log",
    shell:
        "{params.python} -m pipeline motion-summary {params.dirs} --data-label '{params.label}'"
        " --cohort-prefix reports/tables/table_motion_cohort"
        " --demographics-prefix reports/tables/table_motion_demographics"
        " 2> {log} || (cat {log} >&2; exit 1)"


rule motion_figure:
    input:
        logs=ALL_MOTION_LOGS,
        code=CODE,
    output:
        png="reports/figures/fig_motion_{condition}.png",
        pdf="reports/figures/fig_motion_{condition}.pdf",
    params:
        python=PYTHON,
        dirs=" ".join(f"--{e} {d}" for e, d in MOTION_DIRS.items()),
        label=MOTION_LABEL,
        prefix=lambda wildcards: f"reports/figures/fig_motion_{wildcards.condition}",
    conda:
        ENV
    log:
        "logs/motion_figure_{condition}.log",
    shell:
        "{params.python} -m pipeline motion-figure {params.dirs} --condition {wildcards.condition}"
        " --data-label '{params.label}' --prefix {params.prefix} 2> {log}"
        " || (cat {log} >&2; exit 1)"
