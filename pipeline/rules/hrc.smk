# HRC experiments of Chapter 5: the synthetic cohort (default) and per-participant measures.


rule code_fingerprint:
    input:
        SOURCES,
    output:
        CODE,
    params:
        python=PYTHON,
    conda:
        ENV
    log:
        "logs/code_fingerprint.log",
    shell:
        "{params.python} -m pipeline fingerprint {input} --names-only --out {output} 2> {log}"
        " || (cat {log} >&2; exit 1)"


rule resolved_config:
    output:
        "results/config.resolved.yaml",
    params:
        config=config,
    log:
        "logs/resolved_config.log",
    conda:
        ENV
    run:
        import yaml

        from pipeline.io import write_text

        write_text(output[0], yaml.safe_dump(params.config, sort_keys=False))


if SYNTHETIC_HRC:

    rule synthetic_hrc:
        input:
            targets=TARGETS,
            orders=CAR_ORDERS,
            code=CODE,
        output:
            characters=HRC_CHARACTERS,
            questionnaire=HRC_QUESTIONNAIRE,
        params:
            python=PYTHON,
            seed=SEED,
            n=config["synthetic"]["hrc"]["n_participants"],
            rho=config["synthetic"]["hrc"]["within_subject_correlation"],
        conda:
            ENV,
        log:
            "logs/synthetic_hrc.log",
        shell:
            "{params.python} -m pipeline synthesise-hrc --targets {input.targets} --seed {params.seed}"
            " --n-participants {params.n} --correlation {params.rho}"
            " --characters {output.characters} --questionnaire {output.questionnaire}"
            " 2> {log} || (cat {log} >&2; exit 1)"


if config["input"]["interviews"] == "synthetic":

    rule synthetic_interviews:
        input:
            targets=config["synthetic"]["hrc"]["targets"],
            code=CODE,
        output:
            INTERVIEWS,
        params:
            python=PYTHON,
            seed=SEED,
            n=config["synthetic"]["hrc"]["n_participants"],
            agreement=config["synthetic"]["interviews"]["agreement"],
        conda:
            ENV
        log:
            "logs/synthetic_interviews.log",
        shell:
            "{params.python} -m pipeline synthesise-interviews --targets {input.targets}"
            " --seed {params.seed} --n-participants {params.n} --agreement {params.agreement}"
            " --out {output} 2> {log} || (cat {log} >&2; exit 1)"


rule hrc_measures:
    input:
        characters=HRC_CHARACTERS,
        questionnaire=HRC_QUESTIONNAIRE,
        code=CODE,
    output:
        measures="results/hrc/participant_measures.csv",
        car="results/hrc/car_trials.csv",
    params:
        python=PYTHON,
    conda:
        ENV,
    log:
        "logs/hrc_measures.log",
    shell:
        "{params.python} -m pipeline measures --characters {input.characters}"
        " --questionnaire {input.questionnaire} --out {output.measures} --car-out {output.car}"
        " 2> {log} || (cat {log} >&2; exit 1)"
