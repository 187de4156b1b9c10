# Model name -> semantic class (asu_core catalog names) for imported Gazebo worlds.
# Patterns are case-insensitive shell globs; the first rule that matches wins, so the specific
# rules come before the generic ones (e.g. *Bookshelf* before *Book?_*, *desk*lamp* before *desk*).
# A model is classified by its instance name, then the names of the models inside it, then the
# model names of its model:// URIs. docs/formats.md explains the choices.
version: 1
default: other_furniture
rules:
  # AWS RoboMaker bookstore (aws_robomaker_retail_*), from its models/ folder: only the names the
  # generic rules below would get wrong (its chairs, desks and door are left to them).
  - {pattern: "*RetailShopWall*", class: wall}
  - {pattern: "*RetailShopFloor*", class: floor}
  - {pattern: "*RetailShopCeiling*", class: ceiling}
  - {pattern: "*ShopWindow*", class: wall}        # glazed facade: part of the envelope
  - {pattern: "*Bookshelf*", class: bookshelf}
  - {pattern: "*BookstoreLogo*", class: other_furniture}
  - {pattern: "*Spotlight*", class: lamp}
  - {pattern: "*Book?_*", class: other_furniture} # books lying on tables and shelves
  - {pattern: "*Holder*", class: other_furniture}
  - {pattern: "*Tablet*", class: other_furniture} # not a table
  - {pattern: "*SmartSpeaker*", class: other_furniture}
  - {pattern: "*AirConditioner*", class: other_furniture}
  - {pattern: "*SecurityCamera*", class: other_furniture}

  # Generic names. Compounds first (a desk lamp is a lamp, a TV cabinet a cabinet, an arm chair
  # a sofa), then furniture words, so "floor_lamp", "wall_shelf" or "cabinet_door" name the
  # furniture; the structure words (window, door, wall, floor, ceiling) only catch what is left,
  # and "bed" comes last so that "bedroom_wall" or "bedroom_door" are structure.
  - {pattern: "*night*stand*", class: night_stand}
  - {pattern: "*bedside*", class: night_stand}
  - {pattern: "*lamp*", class: lamp}              # floor, desk, table and bedside lamps
  - {pattern: "*chandelier*", class: lamp}
  - {pattern: "*lantern*", class: lamp}
  - {pattern: "*tv*stand*", class: cabinet}       # the low cabinet a television stands on
  - {pattern: "*tv*cabinet*", class: cabinet}
  - {pattern: "*tv*unit*", class: cabinet}
  - {pattern: "*media*console*", class: cabinet}
  - {pattern: "*sofa*", class: sofa}              # also sofa beds
  - {pattern: "*couch*", class: sofa}
  - {pattern: "*settee*", class: sofa}
  - {pattern: "*loveseat*", class: sofa}
  - {pattern: "*armchair*", class: sofa}          # upholstered: PAL's arm_chair is a sofa
  - {pattern: "*arm?chair*", class: sofa}         # arm_chair, arm-chair, "arm chair"
  - {pattern: "*recliner*", class: sofa}
  - {pattern: "*work*bench*", class: table}
  - {pattern: "*cooking*bench*", class: cabinet}  # a kitchen counter
  - {pattern: "*chair*", class: chair}
  - {pattern: "*stool*", class: chair}
  - {pattern: "*bench*", class: chair}            # seating (PAL's bench)
  - {pattern: "*desk*", class: desk}
  - {pattern: "*table*", class: table}            # coffee, side, end, dining, kitchen tables
  - {pattern: "*counter*", class: cabinet}        # kitchen/shop counters are cabinet bodies
  - {pattern: "*sideboard*", class: cabinet}
  - {pattern: "*credenza*", class: cabinet}
  - {pattern: "*cabinet*", class: cabinet}
  - {pattern: "*cupboard*", class: cabinet}
  - {pattern: "*dresser*", class: other_furniture}  # NYU40's dresser, a class this catalog lacks
  - {pattern: "*drawer*", class: other_furniture}   # chest of drawers: a dresser
  - {pattern: "*wardrobe*", class: cabinet}
  - {pattern: "*closet*", class: cabinet}
  - {pattern: "*locker*", class: cabinet}
  - {pattern: "*refrigerator*", class: cabinet}   # a tall box with doors in the kitchen run
  - {pattern: "*fridge*", class: cabinet}
  - {pattern: "*freezer*", class: cabinet}
  - {pattern: "*bookcase*", class: bookshelf}
  - {pattern: "*shoe*rack*", class: bookshelf}    # open shelves, like NYU40's "shelves"
  - {pattern: "*shel*", class: bookshelf}         # shelf, shelves, shelving
  - {pattern: "*rack*", class: other_furniture}   # coat, towel, clothes racks (not a wall)
  - {pattern: "*carpet*", class: floor}           # walkable floor covering (NYU40 "floor mat")
  - {pattern: "*rug*", class: floor}
  - {pattern: "*doormat*", class: floor}
  - {pattern: "*floor*mat*", class: floor}
  - {pattern: "*plant*", class: plant}
  - {pattern: "*flower*", class: plant}
  - {pattern: "*potted*", class: plant}
  - {pattern: "*tree*", class: plant}
  - {pattern: "*fern*", class: plant}
  - {pattern: "*cactus*", class: plant}
  - {pattern: "*bush*", class: plant}
  - {pattern: "*shrub*", class: plant}
  - {pattern: "*bonsai*", class: plant}
  - {pattern: "*television*", class: television}
  - {pattern: "*monitor*", class: television}
  - {pattern: "*screen*", class: television}
  - {pattern: "*tv*", class: television}
  - {pattern: "*computer*", class: television}    # the bookstore's desktop monitors (after *desk*)
  - {pattern: "*light*", class: lamp}
  - {pattern: "*curtain*", class: wall}           # hangs over a window: part of the envelope
  - {pattern: "*blind*", class: wall}
  - {pattern: "*window*", class: wall}
  - {pattern: "*door*", class: door}
  - {pattern: "*wall*", class: wall}
  - {pattern: "*column*", class: wall}            # floor-to-ceiling structure, no own class
  - {pattern: "*pillar*", class: wall}
  - {pattern: "*floor*", class: floor}
  - {pattern: "*ground*", class: floor}
  - {pattern: "*ceiling*", class: ceiling}
  - {pattern: "*bed*", class: bed}
