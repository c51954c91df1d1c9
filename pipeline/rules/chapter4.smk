# Chapter 4: fit the policy models to the individual experiment's logs and the negotiation
# layers (on top of them) to the dyadic one, each in seeded replicates; then Tables 4.1-4.3,
# Section 4.9 and the figures.
wildcard_constraints:
    model="|".join(INDIVIDUAL_MODELS),
    layer="|".join(NEGOTIATION_LAYERS),
    replicate=r"\d+",
    set=r"\d+",


rule fit_policy:
    input:
        fit_input=fit_input("individual"),
    output:
        fit="results/chapter4/{model}/r{replicate}/fit.json",
        replay="results/chapter4/{model}/r{replicate}/replay.parquet",
    params:
        fit_input=lambda wildcards, input: Path(input.fit_input[0]).parent,
        checkpoint=lambda wildcards: f"results/chapter4/{wildcards.model}/r{wildcards.replicate}/checkpoint.pkl",
        seed=SEED,
        settings=json.dumps(CHAPTER4_SETTINGS, sort_keys=True),
        start=lambda wildcards: start_of(wildcards.model),
        inputs=MOTION_DIGEST,
        code=code("fit_policy"),
    threads: config["chapter4"]["threads"]
    conda:
        ENV
    log:
        "logs/fit_policy_{model}_r{replicate}.log",
    shell:
        "python -m pipeline fit-policy --model {wildcards.model} --replicate {wildcards.replicate}"
        " --fit-input {params.fit_input} --seed {params.seed}"
        " --settings {params.settings:q} {params.start} --workers {threads}"
        " --checkpoint {params.checkpoint} --out {output.fit} --replay {output.replay} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule fit_negotiation:
    input:
        fit_input=fit_input("dyadic", interaction=True),
        individual=lambda w: f"results/chapter4/{NEGOTIATION_LAYERS[w.layer].model}/r{w.replicate}/fit.json",
    output:
        fit="results/chapter4/negotiation_{layer}/r{replicate}/fit.json",
        replay="results/chapter4/negotiation_{layer}/r{replicate}/replay.parquet",
    params:
        fit_input=lambda wildcards, input: Path(input.fit_input[0]).parent,
        checkpoint=lambda wildcards: (
            f"results/chapter4/negotiation_{wildcards.layer}/r{wildcards.replicate}/checkpoint.pkl"
        ),
        seed=SEED,
        settings=json.dumps(CHAPTER4_SETTINGS, sort_keys=True),
        start=lambda wildcards: start_of(f"negotiation_{wildcards.layer}"),
        inputs=MOTION_DIGEST,
        code=code("fit_negotiation"),
    threads: config["chapter4"]["threads"]
    conda:
        ENV
    log:
        "logs/fit_negotiation_{layer}_r{replicate}.log",
    shell:
        "python -m pipeline fit-negotiation --layer {wildcards.layer} --replicate {wildcards.replicate}"
        " --individual-fit {input.individual} --fit-input {params.fit_input}"
        " --seed {params.seed} --settings {params.settings:q}"
        " {params.start} --workers {threads} --checkpoint {params.checkpoint}"
        " --out {output.fit} --replay {output.replay} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule score_colour:
    input:
        fit_input=fit_input("individual"),
    output:
        fit="results/chapter4/colour/fit.json",
        replay="results/chapter4/colour/replay.parquet",
    params:
        fit_input=lambda wildcards, input: Path(input.fit_input[0]).parent,
        seed=SEED,
        settings=json.dumps(CHAPTER4_SETTINGS, sort_keys=True),
        inputs=MOTION_DIGEST,
        code=code("score_colour"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/score_colour.log",
    shell:
        "python -m pipeline score-colour --fit-input {params.fit_input}"
        " --seed {params.seed} --settings {params.settings:q}"
        " --out {output.fit} --replay {output.replay} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule chapter4_tables:
    input:
        fits=fits_of(INDIVIDUAL_MODELS) + ["results/chapter4/colour/fit.json"],
        layers=fits_of([f"negotiation_{k}" for k in NEGOTIATION_LAYERS]),
        participants=f"{MOTION_DIRS['dyadic']}/participants.parquet",
        reported=config["reported"],
    output:
        outputs_of(registry.of_rule("chapter4_tables")),
    params:
        registry=helpers.registry_entries(rule="chapter4_tables"),
        label=MOTION_LABEL,
        inputs=MOTION_DIGEST,
        code=code("chapter4_tables"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/chapter4_tables.log",
    shell:
        "python -m pipeline chapter4-tables --fits {input.fits} --layers {input.layers}"
        " --participants {input.participants} --reported {input.reported}"
        " --data-label {params.label:q} --tables-dir reports/tables --figures-dir reports/figures"
        " --comparisons-dir reports/comparison 3>&2 2> {log} || (cat {log} >&2; exit 1)"


# Tables 4.1-4.3 from the reference fits the project ships (data/chapter4/reference_fits/,
# a thorough budget the default run cannot afford), beside the run's own quick fits.
rule reference_tables:
    input:
        shipped=REFERENCE_FITS,
        individual_fit_input=fit_input("individual")[0],
        dyadic_fit_input=fit_input("dyadic")[0],
        reported=config["reported"],
    output:
        outputs_of(registry.of_rule("reference_tables")),
    params:
        registry=helpers.registry_entries(rule="reference_tables"),
        shipped=lambda wildcards, input: Path(input.shipped[0]).parent,
        label=f"reference fits of the synthetic motion cohort (data/chapter4/reference_fits)",
        individual=lambda wildcards, input: Path(input.individual_fit_input).parent,
        dyadic=lambda wildcards, input: Path(input.dyadic_fit_input).parent,
        code=code("reference_tables"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/reference_tables.log",
    shell:
        "python -m pipeline reference-tables --shipped {params.shipped}"
        " --individual-fit-input {params.individual}"
        " --dyadic-fit-input {params.dyadic} --reported {input.reported}"
        " --data-label {params.label:q} --tables-dir reports/tables --figures-dir reports/figures"
        " 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule reference_figures:
    input:
        shipped=REFERENCE_FITS,
        distance=f"{REFERENCE_FITS_DIR}/distance/r1/fit.json",
        negotiation=f"{REFERENCE_FITS_DIR}/negotiation_distance/r1/fit.json",
        individual_fit_input=fit_input("individual"),
        dyadic_fit_input=fit_input("dyadic"),
    output:
        outputs_of(registry.of_rule("reference_figures")),
    params:
        registry=helpers.registry_entries(rule="reference_figures"),
        shipped=lambda wildcards, input: Path(input.shipped[0]).parent,
        label=MOTION_LABEL,
        individual=lambda wildcards, input: Path(input.individual_fit_input[0]).parent,
        dyadic=lambda wildcards, input: Path(input.dyadic_fit_input[0]).parent,
        seed=SEED,
        settings=json.dumps(CHAPTER4_SETTINGS, sort_keys=True),
        inputs=MOTION_DIGEST,
        code=code("chapter4_figures"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/reference_figures.log",
    shell:
        "python -m pipeline chapter4-figures --shipped {params.shipped}"
        " --individual-fit-input {params.individual}"
        " --dyadic-fit-input {params.dyadic}"
        " --distance-fit {input.distance} --negotiation-fit {input.negotiation}"
        " --seed {params.seed} --settings {params.settings:q}"
        " --data-label {params.label:q} --figures-dir reports/figures 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule chapter4_figures:
    input:
        individual_fit_input=fit_input("individual"),
        dyadic_fit_input=fit_input("dyadic"),
        distance="results/chapter4/distance/r1/fit.json",
        negotiation="results/chapter4/negotiation_distance/r1/fit.json",
    output:
        outputs_of(registry.of_rule("chapter4_figures")),
    params:
        registry=helpers.registry_entries(rule="chapter4_figures"),
        label=MOTION_LABEL,
        individual=lambda wildcards, input: Path(input.individual_fit_input[0]).parent,
        dyadic=lambda wildcards, input: Path(input.dyadic_fit_input[0]).parent,
        seed=SEED,
        settings=json.dumps(CHAPTER4_SETTINGS, sort_keys=True),
        inputs=MOTION_DIGEST,
        code=code("chapter4_figures"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/chapter4_figures.log",
    shell:
        "python -m pipeline chapter4-figures"
        " --individual-fit-input {params.individual}"
        " --dyadic-fit-input {params.dyadic}"
        " --distance-fit {input.distance} --negotiation-fit {input.negotiation}"
        " --seed {params.seed} --settings {params.settings:q}"
        " --data-label {params.label:q} --figures-dir reports/figures 3>&2 2> {log} || (cat {log} >&2; exit 1)"


# Parameter recovery: people who decide with a Distance DNF of known parameters, fitted.
rule recover:
    output:
        "results/chapter4/recovery/set{set}.json",
    params:
        seed=SEED,
        settings=json.dumps(RECOVERY_SETTINGS, sort_keys=True),
        checkpoint=lambda wildcards: f"results/chapter4/recovery/set{wildcards.set}.checkpoint.pkl",
        code=code("recovery"),
    threads: config["chapter4"]["threads"]
    conda:
        ENV
    log:
        "logs/recover_set{set}.log",
    shell:
        "python -m pipeline recover --set {wildcards.set} --seed {params.seed} --settings {params.settings:q}"
        " --workers {threads} --checkpoint {params.checkpoint} --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule recovery_exhibits:
    input:
        expand("results/chapter4/recovery/set{set}.json", set=RECOVERY_SETS),
    output:
        outputs_of(registry.of_rule("recovery_exhibits")),
    params:
        registry=helpers.registry_entries(rule="recovery_exhibits"),
        label=f"synthetic recovery cohorts, seed {SEED}",
        code=code("recovery_exhibits"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/recovery_exhibits.log",
    shell:
        "python -m pipeline recovery-exhibits --records {input} --data-label {params.label:q}"
        " --tables-dir reports/tables --figures-dir reports/figures 3>&2 2> {log} || (cat {log} >&2; exit 1)"
