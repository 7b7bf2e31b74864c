"""The window itself: the frame loop, the ImGui bridge and renderer, the layout, the look, and its
GL-side glue (mesh uploads, dialogs)."""
