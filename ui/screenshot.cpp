#include "ui/screenshot.h"

#include <QPainter>
#include <QSvgGenerator>

#include "ui/field_painter.h"
#include "ui/referee_bar.h"

namespace skillscope::ui {
namespace {

constexpr int kBar = 28;

void render(QPainter& p, const replay::FrameView& view, const skills::SkillsConfig& cfg,
            OverlaySet overlays, QSize size) {
  paint_referee_bar(p, QRectF(0, 0, size.width(), kBar), view.frame.referee, view.t);
  const QRectF field(0, kBar, size.width(), size.height() - kBar);
  FieldTransform t;
  t.fit(view.frame.field, field);
  p.save();
  p.setClipRect(field);
  paint_frame(p, field, view, PaintContext{t, cfg, overlays});
  p.restore();
}

}  // namespace

QImage render_frame(const replay::FrameView& view, const skills::SkillsConfig& cfg,
                    OverlaySet overlays, QSize size) {
  QImage img(size, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::black);
  QPainter p(&img);
  render(p, view, cfg, overlays, size);
  return img;
}

bool save_frame(const QString& path, const replay::FrameView& view, const skills::SkillsConfig& cfg,
                OverlaySet overlays, QSize size, QString* error) {
  if (path.endsWith(".svg", Qt::CaseInsensitive)) {
    QSvgGenerator svg;
    svg.setFileName(path);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle("skillscope field");
    QPainter p;
    if (!p.begin(&svg)) {
      if (error) *error = QObject::tr("cannot write %1").arg(path);
      return false;
    }
    render(p, view, cfg, overlays, size);
    return p.end();
  }
  if (!render_frame(view, cfg, overlays, size).save(path)) {
    if (error)
      *error = QObject::tr("cannot write %1 (unknown image format or unwritable folder)").arg(path);
    return false;
  }
  return true;
}

}  // namespace skillscope::ui
