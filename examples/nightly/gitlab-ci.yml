# GitLab CI: a scheduled pipeline (CI/CD > Schedules, nightly) on a Debian 12 runner.
# The store must outlive the job: keep it in a cache (or a mounted volume on a shell runner).
arcverify-nightly:
  image: debian:12
  rules:
    - if: $CI_PIPELINE_SOURCE == "schedule"
  cache:
    key: arcverify-history
    paths: [nightly/history.sqlite]
  script:
    - bash scripts/setup-debian.sh
    - cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j"$(nproc)"
    - ARCVERIFY=build/arcverify scripts/nightly.sh --root nightly --mutate 7 --hunt 600
  artifacts:
    when: always
    reports:
      junit: nightly/runs/*/junit.xml
    paths: [nightly/runs/, nightly/trend/]
    expire_in: 30 days
