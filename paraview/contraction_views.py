# ParaView views of one member of the sudden-contraction study, written by `contraction render RUN_DIR` into
# RUN_DIR/render/views.py with the member's configuration below (cameras, inputs, titles).
#
#   interactively:   ParaView > View > Python Shell > Run Script > views.py   (or: pvpython views.py)
#   pictures:        xvfb-run -a pvbatch views.py --save DIR      (`contraction render` runs pvbatch on its own Xvfb)
#
# Views: "flow" (axial slice coloured by |U|, particle tracks by speed), "wall" (the reducing wall's inner edge with
# the mesh edges, the tracks and the first-contact points), "erosion" (the reducing wall from upstream, coloured by
# erosion depth, the sample region outlined). Everything is drawn with parallel projection from the cameras below,
# so a world point lands on a known pixel (scripts/contraction/views/pictures.py: project). Tracks and contact points are
# folded onto the meridional plane: a particle is drawn at its radius above the axis.
import json
import os
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetScalarBar, LegacyVTKReader,
                             OpenFOAMReader, Render, Ruler, SaveScreenshot, Show, Slice, Text,
                             XMLUnstructuredGridReader)

CONFIG = json.loads(r"""@{config_json}""")

BLACK = [0.0, 0.0, 0.0]
#: layer colours (I, J, feed): far from every colour of the Viridis and Inferno maps used for the fields
LAYER_COLOURS = {2: [1.0, 0.0, 1.0], 3: [0.0, 0.85, 1.0], 4: [0.45, 0.45, 0.45]}


def data_dir():
    """The render folder (tracks.vtu, contacts.vtu, ...): this script's folder when Python knows it (pvbatch,
    pvpython), else the folder it was written into."""
    here = os.path.dirname(os.path.abspath(globals().get("__file__", "")))
    return here if os.path.isfile(os.path.join(here, "tracks.vtu")) else CONFIG["data_dir"]


def data_path(name):
    return os.path.join(data_dir(), name)


def run_path(rel):
    """A file of the member run directory."""
    return os.path.join(CONFIG["run_dir"], rel)


def new_view(name):
    view = CreateView("RenderView")
    view.ViewSize = CONFIG["image_size"]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    return view


def place_camera(view, name):
    """The view's parallel projection (after every Show: paraview.simple resets the camera of an empty view)."""
    cam = CONFIG["cameras"][name]
    view.CameraParallelProjection = 1
    view.CameraPosition = cam["position"]
    view.CameraFocalPoint = cam["focal"]
    view.CameraViewUp = cam["up"]
    view.CameraParallelScale = cam["parallel_scale"]


def scalar_bar(display, view, array, title, preset, value_range, position, horizontal=False):
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset(preset, True)
    lut.RescaleTransferFunction(float(value_range[0]), float(value_range[1]))
    lut.AutomaticRescaleRangeMode = "Never"
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    style_bar(bar, position, horizontal)
    return lut


def flat(display):
    """Unlit colours: a value's colour is the colour bar's, whatever the surface's orientation to the light."""
    display.Ambient = 1.0
    display.Diffuse = 0.0
    display.Specular = 0.0


def style_bar(bar, position, horizontal=False):
    size = CONFIG["font_size"]
    bar.TitleFontSize = size
    bar.LabelFontSize = size - 2
    bar.TitleColor = BLACK
    bar.LabelColor = BLACK
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Horizontal" if horizontal else "Vertical"
    bar.Position = position
    bar.ScalarBarLength = 0.26 if horizontal else 0.55
    bar.ScalarBarThickness = 20
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = "%.3g"
    bar.RangeLabelFormat = "%.3g"


def title(view, text):
    source = Text(Text=text)
    display = Show(source, view)
    display.WindowLocation = "Upper Left Corner"
    display.FontSize = CONFIG["font_size"]
    display.Color = BLACK
    display.BackgroundColor = [1.0, 1.0, 1.0, 0.85]
    display.ShowBorder = "Always"
    display.BorderColor = [1.0, 1.0, 1.0]


def scale_bar(view, start, end):
    """A ruler from start to end (world, m) labelled in mm."""
    ruler = Ruler(Point1=start, Point2=end)
    display = Show(ruler, view)
    display.Scale = 1000.0
    display.LabelFormat = "%.3g mm"
    display.AxisColor = BLACK
    display.Color = BLACK
    display.FontSize = CONFIG["font_size"]
    display.AxisLineWidth = 3.0
    display.NumberOfTicks = 2


def ruler_ends(name, length, corner=(0.06, 0.08)):
    """World end points of a horizontal ruler of `length` (m) at `corner` (fractions of the picture from its lower
    left corner) of view `name`, 1 cm in front of the scene."""
    cam = CONFIG["cameras"][name]
    width, height = CONFIG["image_size"]
    s = cam["parallel_scale"]
    half_w = s * width / height
    start = [cam["focal"][k] + cam["right"][k] * (-half_w + 2 * half_w * corner[0])
             + cam["up"][k] * (-s + 2 * s * corner[1]) + 0.01 * (cam["position"][k] - cam["focal"][k])
             for k in range(3)]
    end = [start[k] + cam["right"][k] * length for k in range(3)]
    return start, end


def flow_slice(view):
    inputs = CONFIG["inputs"]
    reader = OpenFOAMReader(FileName=run_path(inputs["foam_case"]))
    reader.MeshRegions = ["internalMesh"]
    reader.CellArrays = ["U"]
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    latest = max(times)
    view.ViewTime = latest
    cut = Slice(Input=reader)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [0.0, 1e-9, 0.0]
    cut.SliceType.Normal = [0.0, 1.0, 0.0]
    cut.Triangulatetheslice = 0
    cut.UpdatePipeline(latest)
    display = Show(cut, view)
    flat(display)
    return cut, display, latest


def show_tracks(view, position, horizontal=False):
    tracks = XMLUnstructuredGridReader(FileName=[data_path("tracks.vtu")])
    display = Show(tracks, view)
    ColorBy(display, ("POINTS", "speed"))
    speed = tracks.PointData["speed"].GetRange() if "speed" in tracks.PointData.keys() else (0.0, 1.0)
    display.LineWidth = 2.0
    scalar_bar(display, view, "speed", "particle speed (m/s)", "Inferno (matplotlib)", (0.0, max(speed[1], 1e-6)),
               position, horizontal)
    return display


def show_contacts(view, filename, point_size, position):
    contacts = XMLUnstructuredGridReader(FileName=[data_path(filename)])
    display = Show(contacts, view)
    display.SetRepresentationType("Points")
    display.PointSize = point_size
    flat(display)
    ColorBy(display, ("POINTS", "layer"))
    lut = GetColorTransferFunction("layer")
    lut.InterpretValuesAsCategories = 1
    contacts.UpdatePipeline()
    present = contacts.PointData["layer"].GetRange() if "layer" in contacts.PointData.keys() else (2, 3)
    codes = [int(k) for k in sorted(CONFIG["layers"]) if present[0] <= int(k) <= present[1]] or [2, 3]
    lut.Annotations = [x for k in codes for x in (str(k), CONFIG["layers"][str(k)])]
    lut.IndexedColors = [c for k in codes for c in LAYER_COLOURS[k]]
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "first contact"
    bar.ComponentTitle = ""
    style_bar(bar, position)
    bar.ScalarBarLength = 0.25
    return display


def flow_view():
    inputs = CONFIG["inputs"]
    view = new_view("flow")
    cut, display, t = flow_slice(view)
    ColorBy(display, ("POINTS", "U", "Magnitude"))
    umax = cut.PointData["U"].GetRange(-1)[1] if "U" in cut.PointData.keys() else 1.0
    scalar_bar(display, view, "U", "liquid speed (m/s)", "Viridis (matplotlib)", (0.0, umax), [0.70, 0.13],
               horizontal=True)
    if CONFIG["particles"]:
        show_tracks(view, [0.70, 0.80], horizontal=True)
    title(view, "%s, t = %.3g s: liquid speed in the axial plane; particle tracks at their radius"
          % (inputs["title"], t))
    scale_bar(view, *ruler_ends("flow", 0.01, corner=(0.72, 0.045)))
    return view


def wall_view():
    inputs = CONFIG["inputs"]
    view = new_view("wall")
    cut, display, t = flow_slice(view)
    display.ColorArrayName = ["POINTS", ""]
    display.SetRepresentationType("Surface With Edges")
    display.DiffuseColor = [0.93, 0.93, 0.93]
    display.AmbientColor = [0.93, 0.93, 0.93]
    display.EdgeColor = [0.55, 0.55, 0.55]
    if CONFIG["particles"]:
        show_tracks(view, [0.90, 0.35])
        show_contacts(view, "contacts_rz.vtu", 12, [0.90, 0.05])
    title(view, "%s: the reducing wall's inner edge; first contacts (particle centres)" % inputs["title"])
    scale_bar(view, *ruler_ends("wall", 0.001))
    return view


def erosion_view():
    inputs = CONFIG["inputs"]
    view = new_view("erosion")
    wall = LegacyVTKReader(FileNames=[run_path(inputs["erosion_map"])])
    display = Show(wall, view)
    flat(display)
    field = inputs["depth_field"]
    ColorBy(display, ("CELLS", field))
    wall.UpdatePipeline()
    top = wall.CellData[field].GetRange()[1] if field in wall.CellData.keys() else 1.0
    hours = inputs.get("exposure_h")
    model = field[len("depth_"):-len("_um")]
    unit = "erosion depth (\u00b5m, %s)" % model + (" after %.3g h" % hours if hours else "")
    scalar_bar(display, view, field, unit, "Reds", (0.0, max(top, 1e-9)), [0.86, 0.36])
    GetColorTransferFunction(field).InvertTransferFunction()    # white where nothing eroded
    edges = XMLUnstructuredGridReader(FileName=[data_path("sample.vtu")])
    edge_display = Show(edges, view)
    edge_display.ColorArrayName = ["POINTS", ""]
    edge_display.DiffuseColor = [0.0, 0.8, 0.2]
    edge_display.AmbientColor = [0.0, 0.8, 0.2]
    edge_display.LineWidth = 3.0
    if CONFIG["particles"]:
        show_contacts(view, "contacts.vtu", 7, [0.86, 0.05])
    title(view, "%s: reducing wall from upstream; green: sample region" % inputs["title"])
    scale_bar(view, *ruler_ends("erosion", 0.01, corner=(0.06, 0.5)))
    return view


BUILDERS = {"flow": flow_view, "wall": wall_view, "erosion": erosion_view}


def main(argv):
    save = argv[argv.index("--save") + 1] if "--save" in argv else None
    for name in CONFIG["views"]:
        view = BUILDERS[name]()
        Render(view)              # paraview.simple resets the camera at the first Render of a session: then place it
        place_camera(view, name)
        Render(view)
        if save:
            SaveScreenshot(os.path.join(save, name + ".png"), view, ImageResolution=CONFIG["image_size"],
                           FontScaling="Do not scale fonts", TransparentBackground=0)
            print("render: %s.png" % name)
        else:
            from paraview.simple import AssignViewToLayout
            AssignViewToLayout(view=view)


main(sys.argv)
