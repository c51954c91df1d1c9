# Motion logs of the human-human experiments (Chapter 4): the synthetic cohort (default),
# the fitting input (validated, downsampled, labelled), the cohort summary and sanity figures.
wildcard_constraints:
    experiment="|".join(MOTION_EXPERIMENTS),
    condition="|".join(MOTION_CONDITIONS),


if SYNTHETIC_MOTION:

    rule synthetic_motion:
        output:
            [f"data/raw/synthetic/motion/{{experiment}}/{t}.parquet" for t in MOTION_TABLES],
        params:
            seed=SEED,
            settings=json.dumps(config["synthetic"]["motion"], sort_keys=True),
            out_dir=lambda wildcards: f"data/raw/synthetic/motion/{wildcards.experiment}",
            code=code("synthesise_motion"),
        group:
            "inputs"
        conda:
            ENV
        log:
            "logs/synthetic_motion_{experiment}.log",
        shell:
            "python -m pipeline synthesise-motion --experiment {wildcards.experiment}"
            " --settings {params.settings:q} --seed {params.seed} --out-dir {params.out_dir} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule motion_fit_input:
    input:
        logs=lambda wildcards: motion_logs(wildcards.experiment),
    output:
        [str(p) for p in fit_input_paths("results/motion/{experiment}").values()],
    params:
        logs=lambda wildcards: MOTION_DIRS[wildcards.experiment],
        out_dir=lambda wildcards, output: Path(output[0]).parent,
        factor=config["motion"]["downsample"],
        inputs=MOTION_DIGEST,
        code=code("motion_fit_input"),
    group:
        "inputs"
    conda:
        ENV
    log:
        "logs/motion_fit_input_{experiment}.log",
    shell:
        "python -m pipeline motion-fit-input --logs {params.logs} --factor {params.factor} --out-dir {params.out_dir} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule dyad_interaction:
    input:
        logs=motion_logs("dyadic"),
    output:
        str(fit_input_paths(FIT_INPUT_DIR["dyadic"], interaction=True)["interaction"]),
    params:
        logs=lambda wildcards, input: Path(input.logs[0]).parent,
        inputs=MOTION_DIGEST,
        code=code("dyad_interaction"),
    group:
        "inputs"
    conda:
        ENV
    log:
        "logs/dyad_interaction.log",
    shell:
        "python -m pipeline dyad-interaction --logs {params.logs} --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule motion_summary:
    input:
        logs=ALL_MOTION_LOGS,
    output:
        outputs_of(registry.of_rule("motion_summary")),
    params:
        registry=helpers.registry_entries(rule="motion_summary"),
        dirs=" ".join(f"--{e} {d}" for e, d in MOTION_DIRS.items()),
        label=MOTION_LABEL,
        inputs=MOTION_DIGEST,
        code=code("motion_summary"),
    group:
        "inputs"
    conda:
        ENV
    log:
        "logs/motion_summary.log",
    shell:
        "python -m pipeline motion-summary {params.dirs} --data-label {params.label:q}"
        " --tables-dir reports/tables 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule motion_figure:
    input:
        logs=ALL_MOTION_LOGS,
    output:
        png="reports/figures/fig_motion_{condition}.png",
        pdf="reports/figures/fig_motion_{condition}.pdf",
    params:
        registry=lambda w: helpers.registry_entries(exhibit=f"fig_motion_{w.condition}"),
        dirs=" ".join(f"--{e} {d}" for e, d in MOTION_DIRS.items()),
        label=MOTION_LABEL,
        inputs=MOTION_DIGEST,
        code=code("motion_figure"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/motion_figure_{condition}.log",
    shell:
        "python -m pipeline motion-figure {params.dirs} --figure-id fig_motion_{wildcards.condition}"
        " --data-label {params.label:q} --figures-dir reports/figures 3>&2 2> {log} || (cat {log} >&2; exit 1)"
