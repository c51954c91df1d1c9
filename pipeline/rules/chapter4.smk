# Chapter 4: fit the policy models to the individual experiment's logs and the negotiation
# layer to the dyadic one, then Tables 4.1-4.3, Section 4.9 and the figures.
wildcard_constraints:
    model="|".join(INDIVIDUAL_MODELS),
    dyadic_condition="|".join(NEGOTIATION_MODELS),


rule fit_policy:
    input:
        fit_input="results/motion/individual/fit_input.parquet",
        logs=motion_logs("individual"),
    output:
        fit="results/chapter4/{model}/fit.json",
        replay="results/chapter4/{model}/replay.parquet",
    params:
        logs=lambda wildcards, input: Path(input.logs[0]).parent,
        checkpoint=lambda wildcards: f"results/chapter4/{wildcards.model}/checkpoint.pkl",
        seed=SEED,
        settings=json.dumps(CHAPTER4_SETTINGS, sort_keys=True),
        code=code("fit"),
    threads: 2
    conda:
        ENV
    log:
        "logs/fit_policy_{model}.log",
    shell:
        STEP + " fit-policy --model {wildcards.model} --fit-input {input.fit_input}"
        " --logs {params.logs} --seed {params.seed} --settings {params.settings:q}"
        " --workers {threads} --checkpoint {params.checkpoint}"
        " --out {output.fit} --replay {output.replay} " + LOGGED


rule fit_negotiation:
    input:
        fit_input="results/motion/dyadic/fit_input.parquet",
        logs=motion_logs("dyadic"),
        individual=lambda wildcards: (
            f"results/chapter4/{NEGOTIATION_MODELS[wildcards.dyadic_condition]}/fit.json"
        ),
    output:
        fit="results/chapter4/negotiation_{dyadic_condition}/fit.json",
        replay="results/chapter4/negotiation_{dyadic_condition}/replay.parquet",
    params:
        logs=lambda wildcards, input: Path(input.logs[0]).parent,
        checkpoint=lambda wildcards: (
            f"results/chapter4/negotiation_{wildcards.dyadic_condition}/checkpoint.pkl"
        ),
        seed=SEED,
        settings=json.dumps(CHAPTER4_SETTINGS, sort_keys=True),
        code=code("fit"),
    threads: 2
    conda:
        ENV
    log:
        "logs/fit_negotiation_{dyadic_condition}.log",
    shell:
        STEP + " fit-negotiation --condition {wildcards.dyadic_condition}"
        " --individual-fit {input.individual} --fit-input {input.fit_input}"
        " --logs {params.logs} --seed {params.seed} --settings {params.settings:q}"
        " --workers {threads} --checkpoint {params.checkpoint}"
        " --out {output.fit} --replay {output.replay} " + LOGGED


rule chapter4_tables:
    input:
        fits=expand("results/chapter4/{model}/fit.json", model=INDIVIDUAL_MODELS),
        negotiation=expand(
            "results/chapter4/negotiation_{condition}/fit.json", condition=NEGOTIATION_MODELS
        ),
        dyadic=motion_logs("dyadic"),
        reported=config["reported"],
    output:
        outputs_of(registry.of_rule("chapter4_tables")),
    params:
        label=MOTION_LABEL,
        dyadic=lambda wildcards, input: Path(input.dyadic[0]).parent,
        code=code("chapter4"),
    conda:
        ENV
    log:
        "logs/chapter4_tables.log",
    shell:
        STEP + " chapter4-tables --fits {input.fits} --negotiation-fits {input.negotiation}"
        " --dyadic-logs {params.dyadic} --reported {input.reported}"
        " --data-label {params.label:q} --tables-dir reports/tables"
        " --comparisons-dir reports/comparison " + LOGGED


rule chapter4_figures:
    input:
        individual_fit_input="results/motion/individual/fit_input.parquet",
        individual_logs=motion_logs("individual"),
        dyadic_fit_input="results/motion/dyadic/fit_input.parquet",
        dyadic_logs=motion_logs("dyadic"),
        distance="results/chapter4/distance/fit.json",
        negotiation="results/chapter4/negotiation_distance/fit.json",
    output:
        outputs_of(registry.of_rule("chapter4_figures")),
    params:
        label=MOTION_LABEL,
        individual=lambda wildcards, input: Path(input.individual_logs[0]).parent,
        dyadic=lambda wildcards, input: Path(input.dyadic_logs[0]).parent,
        seed=SEED,
        settings=json.dumps(CHAPTER4_SETTINGS, sort_keys=True),
        code=code("chapter4"),
    conda:
        ENV
    log:
        "logs/chapter4_figures.log",
    shell:
        STEP + " chapter4-figures"
        " --individual-fit-input {input.individual_fit_input} --individual-logs {params.individual}"
        " --dyadic-fit-input {input.dyadic_fit_input} --dyadic-logs {params.dyadic}"
        " --distance-fit {input.distance} --negotiation-fit {input.negotiation}"
        " --seed {params.seed} --settings {params.settings:q}"
        " --data-label {params.label:q} --figures-dir reports/figures " + LOGGED
