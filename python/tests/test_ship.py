"""Ships: bundled, loaded, saved, read by key, edited as copies, pickled."""

import pickle

import pytest

import quadrant


def test_bundled_tanker_reads_its_coefficients():
    ship = quadrant.Ship.bundled("tanker")
    # Table 3 of Oltmann and Sharma (1984): k_LR = 5.3 for the tanker.
    assert ship["rudder.k_LR"] == 5.3
    assert ship == quadrant.Ship.bundled("tanker")
    assert ship != quadrant.Ship.bundled("container")


def test_coefficients_catalogue():
    ship = quadrant.Ship.bundled("tanker")
    catalogue = ship.coefficients()
    entry = next(c for c in catalogue if c["key"] == "rudder.k_LR")
    assert entry["group"] == "rudder"
    assert entry["unit"] == "-"
    assert entry["value"] == ship["rudder.k_LR"]
    assert entry["symbol"] and entry["meaning"]
    assert {"key", "symbol", "unit", "group", "equation", "meaning", "value"} <= set(entry)
    assert len({c["key"] for c in catalogue}) == len(catalogue) > 50
    for c in catalogue:
        assert ship[c["key"]] == c["value"]


def test_edited_copy_differs_and_the_original_does_not():
    ship = quadrant.Ship.bundled("tanker")
    edited = ship.with_(**{"rudder.k_LR": 10.6})
    assert edited["rudder.k_LR"] == 10.6
    assert ship["rudder.k_LR"] == 5.3
    assert edited != ship
    base = quadrant.run(ship, "csrs", "turning:35")
    more = quadrant.run(edited, "csrs", "turning:35")
    # Twice the lift growth with slipstream turns the ship tighter.
    assert abs(more.characteristics["tactical_diameter_m"]) < abs(
        base.characteristics["tactical_diameter_m"]
    )
    assert quadrant.run(ship, "csrs", "turning:35").characteristics == base.characteristics


def test_save_and_load_round_trip(tmp_path):
    edited = quadrant.Ship.bundled("tanker").with_(**{"rudder.k_LR": 7.25})
    path = tmp_path / "edited.toml"
    edited.save(str(path))
    loaded = quadrant.Ship.load(str(path))
    assert loaded == edited
    assert loaded["rudder.k_LR"] == 7.25
    assert quadrant.Ship(path.read_text()) == edited


def test_unknown_key_and_invalid_edit_raise_coefficient_error():
    ship = quadrant.Ship.bundled("tanker")
    with pytest.raises(quadrant.CoefficientError, match="no coefficient `rudder.nope`"):
        ship["rudder.nope"]
    with pytest.raises(quadrant.CoefficientError, match="rudder.k_LR"):
        ship.with_(**{"rudder.k_LR": -1.0})
    assert issubclass(quadrant.CoefficientError, quadrant.QuadrantError)


def test_ship_file_errors_carry_the_cli_message(cli, tmp_path):
    missing = tmp_path / "missing.toml"
    message = cli.error("run", "--ship", str(missing), "--condition", "csrs",
                        "--maneuver", "turning:35")
    with pytest.raises(quadrant.ShipFileError) as raised:
        quadrant.Ship.load(str(missing))
    assert str(raised.value) == message
    broken = tmp_path / "broken.toml"
    text = quadrant.Ship.bundled("tanker").to_toml().replace("k_LR = 5.3", "k_LR = -5.3")
    broken.write_text(text)
    message = cli.error("run", "--ship", str(broken), "--condition", "csrs",
                        "--maneuver", "turning:35")
    with pytest.raises(quadrant.ShipFileError) as raised:
        quadrant.Ship.load(str(broken))
    assert str(raised.value) == message
    assert "k_LR" in message
    with pytest.raises(quadrant.ShipFileError, match="no bundled ship `dinghy`"):
        quadrant.Ship.bundled("dinghy")


def test_ship_pickles():
    edited = quadrant.Ship.bundled("tanker").with_(**{"rudder.k_LR": 6.1})
    back = pickle.loads(pickle.dumps(edited))
    assert back == edited
    assert back["rudder.k_LR"] == 6.1
