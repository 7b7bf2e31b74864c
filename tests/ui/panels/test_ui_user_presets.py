"""The window with the user's own presets: named with --material, and offered
in the Material panel's preset list, the user's file winning over a shipped
preset of the same name (the rule of docs/scene-format.md, "Preset names")."""
from __future__ import annotations

from ui_support import close_explorer, frames, open_explorer, window_test, xvfb_display  # noqa: F401


@window_test
def test_window_opens_on_a_user_preset_named_on_the_command_line(tmp):
    from app.scene import Material, presets_dir, save_preset

    presets = tmp / "config" / "lighting-explorer" / "presets"
    presets.mkdir(parents=True)
    shiny_gold = Material((0.3, 0.2, 0.05), (0.8, 0.6, 0.2), (1.0, 0.9, 0.6), 300.0, "shiny_gold")
    my_gold = Material((0.5, 0.5, 0.5), (0.1, 0.1, 0.1), (0.0, 0.0, 0.0), 2.0, "gold")
    save_preset(shiny_gold, presets / "shiny_gold.json")
    save_preset(my_gold, presets / "gold.json")
    config = open_explorer(material="shiny_gold")  # what `lighting-explorer --material shiny_gold` does
    try:
        frames(config, 2)
        assert config.state.scene.material == shiny_gold, config.state.status
        listed = dict(config.state.presets)
        assert listed["shiny_gold"] == str(presets / "shiny_gold.json")
        assert listed["gold"] == str(presets / "gold.json")
        assert listed["emerald"] == str(presets_dir() / "emerald.json")
        assert [name for name, _ in config.state.presets].count("gold") == 1
    finally:
        close_explorer(config)
