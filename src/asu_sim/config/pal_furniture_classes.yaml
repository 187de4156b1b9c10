# Model folder name -> semantic class for the PAL furniture models (../shared/models/pal_furniture,
# Apache-2.0; its SOURCE.md gives the same table). For LoadModelLibrary (asu_sim
# model_library_loader.h) via ModelLibraryOptions.class_map_path / --model-library-classes.
# Exact names, one rule each; anything else is skipped, so a new folder is never guessed at.
version: 1
default: skip
rules:
  - {pattern: "arm_chair", class: sofa}
  - {pattern: "goetz_sofa", class: sofa}
  - {pattern: "sofa", class: sofa}
  - {pattern: "dining_chair", class: chair}
  - {pattern: "kitchen_chair", class: chair}
  - {pattern: "ikea_ektorp_chair", class: chair}
  - {pattern: "ikea_folke_chair", class: chair}
  - {pattern: "ikea_harry_chair", class: chair}
  - {pattern: "ikea_stefan_chair", class: chair}
  - {pattern: "ikea_urban_chair", class: chair}
  - {pattern: "bench", class: chair}
  - {pattern: "kitchen_table", class: table}
  - {pattern: "macrolink_small_table", class: table}
  - {pattern: "macrolink_table", class: table}
  - {pattern: "reemc_table", class: table}
  - {pattern: "reviews_table", class: table}
  - {pattern: "table_0m8", class: table}
  - {pattern: "table_1m", class: table}
  - {pattern: "closet", class: cabinet}
  - {pattern: "wardrobe", class: cabinet}
  - {pattern: "sideboard", class: cabinet}
  - {pattern: "reemc_cabinet", class: cabinet}
  - {pattern: "reemc_bookshelf", class: bookshelf}
  - {pattern: "floor_lamp", class: lamp}
  - {pattern: "lamp", class: lamp}
  - {pattern: "tv", class: television}
