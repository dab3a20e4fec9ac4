site_name: halfcar
site_description: Where the battery of an electric car with in-wheel motors should sit for the best ride
docs_dir: docs
site_dir: target/site
theme:
  name: mkdocs
nav:
  - Home: index.md
  - Install: install.md
  - Using the command line: use.md
  - Design studies: design-studies.md
  - Sensitivity and uncertainty: sensitivity.md
  - The battery's vibration life: battery-fatigue.md
  - Tyre patches and suspension stops: tyre-contact.md
  - Controlled suspensions: control.md
  - halfcar as an FMU: fmu.md
  - Configuration: configuration.md
  - From Python: python.md
  - As a Rust crate: rust.md
  - What halfcar found: results.md
  - Validation: validation.md
  - Performance: performance.md
  - Layout of the code: layout.md
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  not_found: warn
