// The export options dialog's rules without the dialog: parsing the typed
// fields (the command line's limits) and remembering them in QSettings.
#include "export_options_dialog.h"

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using quatviewer::ExportKind;
using quatviewer::ExportOptions;
using quatviewer::load_export_options;
using quatviewer::parse_export_options;
using quatviewer::save_export_options;

namespace {

std::string parse(ExportKind kind, const QString& fps, bool whole, const QString& duration, const QString& size,
                  const QString& output, ExportOptions& out)
{
    return parse_export_options(kind, fps, whole, duration, size, output, out);
}

}  // namespace

TEST(ExportOptions, ValidFieldsAreParsed)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    ExportOptions o;
    EXPECT_EQ(parse(ExportKind::Frames, " 12.5 ", false, "2", "320x240", dir.filePath("frames"), o), "");
    EXPECT_EQ(o.fps, 12.5);
    EXPECT_FALSE(o.whole_track);
    EXPECT_EQ(o.duration, 2.0);
    EXPECT_EQ(o.width, 320);
    EXPECT_EQ(o.height, 240);
    EXPECT_EQ(o.output, dir.filePath("frames"));
    // The limits are inclusive, as on the command line.
    EXPECT_EQ(parse(ExportKind::Video, "1", false, "3600", "64x8192", dir.filePath("a.ogv"), o), "");
    EXPECT_EQ(parse(ExportKind::Video, "240", true, "nonsense", "8192x64", dir.filePath("a.ogv"), o), "")
        << "the duration is not read for the whole track";
    EXPECT_TRUE(o.whole_track);
}

TEST(ExportOptions, BadFieldsAreNamedAndLeaveTheOptionsUnchanged)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString out = dir.filePath("f");
    ExportOptions o;
    o.fps = 7;
    const auto starts = [](const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; };
    for (const char* fps : {"0", "0.5", "241", "", "abc", "nan", "inf", "-30", "1e400"})
        EXPECT_TRUE(starts(parse(ExportKind::Frames, fps, true, "", "320x240", out, o), "Frames per second")) << fps;
    for (const char* d : {"0", "-1", "3600.5", "", "x", "nan"})
        EXPECT_TRUE(starts(parse(ExportKind::Frames, "30", false, d, "320x240", out, o), "Duration")) << d;
    for (const char* s : {"", "320", "63x240", "320x8193", "320x240x3", "-320x240", "axb"})
        EXPECT_TRUE(starts(parse(ExportKind::Frames, "30", true, "", s, out, o), "Size")) << s;
    EXPECT_TRUE(starts(parse(ExportKind::Frames, "30", true, "", "320x240", "  ", o), "Output"));
    EXPECT_TRUE(starts(parse(ExportKind::Video, "30", true, "", "320x240", "", o), "Output"));
    // A video into a folder that does not exist, or onto a folder.
    const std::string missing = parse(ExportKind::Video, "30", true, "", "320x240", dir.filePath("no/v.ogv"), o);
    EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
    EXPECT_NE(parse(ExportKind::Video, "30", true, "", "320x240", dir.path(), o).find("is a folder"),
              std::string::npos);
    // Frames into a path that is a file.
    QFile file(dir.filePath("plain"));
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.close();
    EXPECT_NE(parse(ExportKind::Frames, "30", true, "", "320x240", dir.filePath("plain"), o).find("is a file"),
              std::string::npos);
    EXPECT_EQ(o.fps, 7) << "a refused parse leaves the options as they were";
}

TEST(ExportOptions, SettingsRoundTripPerKindAndFallBackFieldByField)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QSettings s(dir.filePath("test.ini"), QSettings::IniFormat);
    ExportOptions fallback;
    fallback.output = "fallback";
    fallback.duration = 4.5;
    // Nothing stored: the fallback.
    ExportOptions o = load_export_options(s, ExportKind::Frames, fallback);
    EXPECT_EQ(o.fps, 30);
    EXPECT_EQ(o.output, "fallback");
    EXPECT_EQ(o.duration, 4.5);

    ExportOptions frames;
    frames.fps = 4;
    frames.whole_track = false;
    frames.duration = 1.25;
    frames.width = 160;
    frames.height = 120;
    frames.output = dir.filePath("frames");
    save_export_options(s, ExportKind::Frames, frames);
    o = load_export_options(s, ExportKind::Frames, fallback);
    EXPECT_EQ(o.fps, 4);
    EXPECT_FALSE(o.whole_track);
    EXPECT_EQ(o.duration, 1.25);
    EXPECT_EQ(o.width, 160);
    EXPECT_EQ(o.height, 120);
    EXPECT_EQ(o.output, frames.output);
    // The video keeps its own output and duration; fps and size are shared.
    o = load_export_options(s, ExportKind::Video, fallback);
    EXPECT_EQ(o.output, "fallback");
    EXPECT_EQ(o.duration, 4.5);
    EXPECT_EQ(o.fps, 4);
    EXPECT_EQ(o.width, 160);

    // Stored values that no longer parse fall back one by one.
    s.setValue("export/fps", "999");
    s.setValue("export/size", "1x1");
    o = load_export_options(s, ExportKind::Frames, fallback);
    EXPECT_EQ(o.fps, 30);
    EXPECT_EQ(o.width, 1280);
    EXPECT_EQ(o.height, 720);
    EXPECT_EQ(o.duration, 1.25);
    EXPECT_EQ(o.output, frames.output);
}
