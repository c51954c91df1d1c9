# Validate once: every input of the run is checked here, together, before any other job
# reads it (schemas, the design, cross-table consistency, sampling rate, physical bounds).
# The typed copies under results/inputs/ are what every downstream job reads, and
# sources.json records each input's path, SHA-256 and kind (real, synthetic, closed-loop).
# A bad input fails here, before any job that could delete or rewrite an earlier output.


rule validate_hrc:
    input:
        characters=HRC_CHARACTERS,
        questionnaire=HRC_QUESTIONNAIRE,
        interviews=INTERVIEWS,
    output:
        **VALIDATED_HRC,
        sources=HRC_SOURCES,
    params:
        kind=HRC_KIND,
        interviews_kind=INTERVIEWS_KIND,
        inputs=HRC_DIGEST,
        code=code("validate"),
    group:
        "hrc_inputs"
    conda:
        ENV
    log:
        "logs/validate_hrc.log",
    shell:
        "python -m pipeline validate-hrc --characters {input.characters:q}"
        " --questionnaire {input.questionnaire:q} --interviews {input.interviews:q}"
        " --kind {params.kind} --interviews-kind {params.interviews_kind}"
        " --out-dir results/inputs/hrc 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule validate_motion:
    input:
        logs=lambda wildcards: raw_motion_logs(wildcards.experiment),
    output:
        [f"results/inputs/motion/{{experiment}}/{t}.parquet" for t in MOTION_TABLES],
        sources="results/inputs/motion/{experiment}/sources.json",
    params:
        logs=lambda wildcards: RAW_MOTION_DIRS[wildcards.experiment],
        rate=config["motion"]["rate_hz"],
        lost=json.dumps(config["motion"]["lost_share"], sort_keys=True),
        kind=MOTION_KIND,
        inputs=MOTION_DIGEST,
        code=code("validate_motion"),
    group:
        "inputs"
    conda:
        ENV
    log:
        "logs/validate_motion_{experiment}.log",
    shell:
        "python -m pipeline validate-motion --experiment {wildcards.experiment}"
        " --logs {params.logs:q} --rate-hz {params.rate} --lost-share {params.lost:q} --kind {params.kind}"
        " --out-dir results/inputs/motion/{wildcards.experiment} 3>&2 2> {log} || (cat {log} >&2; exit 1)"
