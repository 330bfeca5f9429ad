# GitHub Actions: put this in .github/workflows/arcverify-nightly.yml. The container is Debian 12,
# as the set-up script expects; the store is carried from night to night in the Actions cache.
name: arcverify nightly
on:
  schedule:
    - cron: "30 2 * * *"
  workflow_dispatch:
jobs:
  nightly:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - uses: actions/cache@v4
        with:
          path: nightly/history.sqlite
          key: arcverify-history-${{ github.run_id }}
          restore-keys: arcverify-history-
      - run: bash scripts/setup-debian.sh
      - run: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j"$(nproc)"
      - run: ARCVERIFY=build/arcverify scripts/nightly.sh --root nightly --mutate 7 --hunt 600
      - if: always()
        uses: actions/upload-artifact@v4
        with:
          name: arcverify-nightly
          path: |
            nightly/runs/*/junit.xml
            nightly/runs/*/report.html
            nightly/runs/*/summary.json
            nightly/trend/
