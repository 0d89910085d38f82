# The documentation site: `make docs` builds it into site/ (strict: a warning fails the build);
# tests/test_docs.py builds it the same way in `make test`. docs/contributing.md says why mkdocs.
site_name: spica
site_description: Growth of a 3D wheat ear from heading to maturity
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
  palette:
    primary: brown
    accent: amber
exclude_docs: |
  *.py
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
plugins:
  - search
  - autorefs
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            docstring_options:
              warn_unknown_params: false
              warn_missing_types: false
            extensions:
              - docs/griffe_roles.py
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            merge_init_into_class: true
            separate_signature: false
            show_signature_annotations: true
            filters: ["!^_"]
            heading_level: 2
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - User guide:
      - Grow an ear and read its outputs: guide/grow.md
      - Configuration and the model file: guide/configuration.md
      - Varieties: guide/varieties.md
      - "The ear's top and its awns": ear-shape.md
      - Measuring like a CT scanner: guide/profile.md
      - "Many ears: spica batch": guide/batch.md
      - Fitting your own cultivar: guide/fit.md
      - Viewing, Blender and numpy: guide/viewing.md
      - "Any L-system model: spica lsystem": lsystems.md
      - "Plants and plots (in progress)": plots.md
      - "Synthetic labelled images: spica render": images.md
      - "A labelled dataset: spica synth": guide/synth.md
      - "Photoreal images: --engine photoreal": guide/photoreal.md
  - Reference data: reference-data.md
  - Explanation:
      - "The model: organs, development, contact": explanation/model.md
      - "Collision detection: the CCD method and its error bounds": explanation/ccd.md
      - Source layout: explanation/layout.md
  - Gallery: gallery.md
  - API reference:
      - reference/index.md
      - spica.grow: reference/grow.md
      - spica.ccd: reference/ccd.md
      - spica.measure.profile: reference/profile.md
      - spica.batch: reference/batch.md
      - spica.lsystem: reference/lsystem.md
      - spica.surfaces: reference/surfaces.md
      - spica.meshing: reference/meshing.md
      - spica.growth: reference/growth.md
      - spica.phenology: reference/phenology.md
  - Performance: performance.md
  - Contributing: contributing.md
  - Changelog: changelog.md
