# The ball's figure caption, for the site's figure page (see claims/README.md).
bounces:
  title: "Impacts"
  caption: "Impact times of a ball dropped on the ground."
  inputs: [bounces]
