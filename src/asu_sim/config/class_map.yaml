# Model name -> semantic class (asu_core catalog names) for imported Gazebo worlds.
# Patterns are case-insensitive shell globs; the first rule that matches wins, so the specific
# rules come before the generic ones (e.g. *Bookshelf* before *Book*, *InfoDesk* before *Desk*).
# A model is classified by its instance name, then the names of the models inside it, then the
# model names of its model:// URIs.
version: 1
default: other_furniture
rules:
  # AWS RoboMaker bookstore (aws_robomaker_retail_*), from its models/ folder.
  - {pattern: "*RetailShopWall*", class: wall}
  - {pattern: "*RetailShopFloor*", class: floor}
  - {pattern: "*RetailShopCeiling*", class: ceiling}
  - {pattern: "*ShopWindow*", class: wall}        # glazed facade: part of the envelope
  - {pattern: "*Column*", class: wall}            # floor-to-ceiling structure, no own class
  - {pattern: "*Bookshelf*", class: bookshelf}
  - {pattern: "*BookstoreLogo*", class: other_furniture}
  - {pattern: "*InfoDesk*", class: desk}
  - {pattern: "*Desk*", class: desk}
  - {pattern: "*Chair*", class: chair}
  - {pattern: "*Door*", class: door}
  - {pattern: "*Computer*", class: television}    # a desktop monitor: a screen on a stand
  - {pattern: "*LightA*", class: lamp}
  - {pattern: "*Spotlight*", class: lamp}
  - {pattern: "*Book?_*", class: other_furniture} # books lying on tables and shelves
  - {pattern: "*Holder*", class: other_furniture}
  - {pattern: "*Tablet*", class: other_furniture}
  - {pattern: "*SmartSpeaker*", class: other_furniture}
  - {pattern: "*AirConditioner*", class: other_furniture}
  - {pattern: "*SecurityCamera*", class: other_furniture}
  # Generic names: furniture words first, so "floor_lamp", "wall_shelf" or "cabinet_door" name
  # the furniture; the structure words (wall, floor, ceiling, door) only catch what is left.
  - {pattern: "*night*stand*", class: night_stand}
  - {pattern: "*bedside*", class: night_stand}
  - {pattern: "*sofa*", class: sofa}
  - {pattern: "*couch*", class: sofa}
  - {pattern: "*armchair*", class: sofa}
  - {pattern: "*chair*", class: chair}
  - {pattern: "*stool*", class: chair}
  - {pattern: "*bed*", class: bed}
  - {pattern: "*desk*", class: desk}
  - {pattern: "*table*", class: table}
  - {pattern: "*counter*", class: cabinet}        # kitchen/shop counters are cabinet bodies
  - {pattern: "*bookcase*", class: bookshelf}
  - {pattern: "*shel*", class: bookshelf}
  - {pattern: "*cabinet*", class: cabinet}
  - {pattern: "*cupboard*", class: cabinet}
  - {pattern: "*dresser*", class: cabinet}
  - {pattern: "*drawer*", class: cabinet}
  - {pattern: "*wardrobe*", class: cabinet}
  - {pattern: "*closet*", class: cabinet}
  - {pattern: "*lamp*", class: lamp}
  - {pattern: "*light*", class: lamp}
  - {pattern: "*plant*", class: plant}
  - {pattern: "*flower*", class: plant}
  - {pattern: "*tree*", class: plant}
  - {pattern: "*television*", class: television}
  - {pattern: "*monitor*", class: television}
  - {pattern: "*screen*", class: television}
  - {pattern: "*tv*", class: television}
  - {pattern: "*door*", class: door}
  - {pattern: "*wall*", class: wall}
  - {pattern: "*floor*", class: floor}
  - {pattern: "*ground*", class: floor}
  - {pattern: "*ceiling*", class: ceiling}
