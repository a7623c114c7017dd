site_name: schemelab
site_description: A laboratory for the Maury–Preux time-splitting scheme for congested pressureless Euler equations
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
    - search.highlight
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Running: running.md
  - Configuration: configuration.md
  - Models: models.md
  - Step variants: variants.md
  - Back-ends: backends.md
  - Studies: studies.md
  - Gallery: gallery/index.md
  - Findings: findings.md
  - Writing plugins: plugins.md
  - Architecture: architecture.md
  - Testing: testing.md
  - Benchmarks: benchmarks.md
  - Changelog: changelog.md
  - Reference: reference/plugins.md
