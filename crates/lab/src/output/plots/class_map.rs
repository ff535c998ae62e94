//! Maps of classes over two settings, side by side in one PNG: a cell per run, coloured by how
//! it ended, with a short text in it (the stability maps of `sphwave stability`). Rows run down
//! the first setting, columns across the second, in the order they were swept.

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::figure::HEIGHT;
use super::{font, PlotError};

/// One cell: its colour and the text written in it.
pub struct Cell {
    pub fill: RGBColor,
    pub text: String,
}

/// One map: `cells[row][column]`.
pub struct ClassMap {
    pub title: String,
    pub row_label: String,
    pub column_label: String,
    pub rows: Vec<String>,
    pub columns: Vec<String>,
    pub cells: Vec<Vec<Cell>>,
}

/// Width of one map [px].
const MAP_WIDTH: u32 = 760;
/// Height of the legend strip under the maps [px].
const LEGEND: u32 = 70;

/// Draw `maps` side by side into `path`, with `legend` (colour, meaning) along the bottom.
pub fn draw_class_maps(path: &Path, maps: &[ClassMap], legend: &[(RGBColor, &str)]) -> Result<(), PlotError> {
    let fail = |message: String| PlotError::Draw { path: path.to_path_buf(), message };
    font::register().map_err(fail)?;
    draw_on(path, maps, legend).map_err(|e| fail(e.to_string()))
}

fn draw_on(path: &Path, maps: &[ClassMap], legend: &[(RGBColor, &str)]) -> Result<(), Box<dyn std::error::Error>> {
    let width = MAP_WIDTH * maps.len().max(1) as u32;
    let root = BitMapBackend::new(path, (width, HEIGHT + LEGEND)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(HEIGHT);
    for (map, area) in maps.iter().zip(top.split_evenly((1, maps.len().max(1)))) {
        draw_map(&area, map)?;
    }
    let mut x = 30;
    for (colour, meaning) in legend {
        bottom.draw(&Rectangle::new([(x, 20), (x + 26, 46)], colour.filled()))?;
        bottom.draw(&Rectangle::new([(x, 20), (x + 26, 46)], BLACK.stroke_width(1)))?;
        bottom.draw(&Text::new(meaning.to_string(), (x + 34, 24), (font::FAMILY, 18).into_font()))?;
        x += 46 + 9 * meaning.chars().count() as i32;
    }
    root.present()?;
    Ok(())
}

fn draw_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    map: &ClassMap,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let (w, h) = area.dim_in_pixel();
    let (left, top, right, bottom) = (130_i32, 70_i32, 20_i32, 80_i32);
    let (columns, rows) = (map.columns.len().max(1) as i32, map.rows.len().max(1) as i32);
    let cell_w = (w as i32 - left - right) / columns;
    let cell_h = (h as i32 - top - bottom) / rows;
    let centred = |size: i32| (font::FAMILY, size).into_font().color(&BLACK).pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(map.title.clone(), (w as i32 / 2, 30), centred(24)))?;
    for (r, row) in map.cells.iter().enumerate() {
        for (c, cell) in row.iter().enumerate() {
            let (x0, y0) = (left + c as i32 * cell_w, top + r as i32 * cell_h);
            let corners = [(x0, y0), (x0 + cell_w, y0 + cell_h)];
            area.draw(&Rectangle::new(corners, cell.fill.filled()))?;
            area.draw(&Rectangle::new(corners, WHITE.stroke_width(2)))?;
            area.draw(&Text::new(cell.text.clone(), (x0 + cell_w / 2, y0 + cell_h / 2), centred(17)))?;
        }
    }
    for (r, name) in map.rows.iter().enumerate() {
        let y = top + r as i32 * cell_h + cell_h / 2;
        let style = (font::FAMILY, 18).into_font().color(&BLACK).pos(Pos::new(HPos::Right, VPos::Center));
        area.draw(&Text::new(name.clone(), (left - 10, y), style))?;
    }
    for (c, name) in map.columns.iter().enumerate() {
        let x = left + c as i32 * cell_w + cell_w / 2;
        area.draw(&Text::new(name.clone(), (x, top + rows * cell_h + 18), centred(18)))?;
    }
    area.draw(&Text::new(
        map.column_label.clone(),
        (left + columns * cell_w / 2, top + rows * cell_h + 50),
        centred(20),
    ))?;
    let style = (font::FAMILY, 20).into_font().color(&BLACK).pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(map.row_label.clone(), (left / 2 - 20, top - 25), style))?;
    Ok(())
}
