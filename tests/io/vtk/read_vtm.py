#!/usr/bin/env python3
"""Reads a .vtm with VTK's Python module, as ParaView would, and lists what it holds.

Usage: read_vtm.py FILE.vtm
Prints one line per item: "blocks N", "block I NAME CELLS", "point_array I NAME",
"cell_array I NAME", "field NAME". Exits 1 if the file cannot be read.
"""
import sys

import vtk


def main(path):
    reader = vtk.vtkXMLMultiBlockDataReader()
    reader.SetFileName(path)
    reader.Update()
    output = reader.GetOutput()
    if output is None or reader.GetErrorCode() != 0:
        return 1
    print("blocks", output.GetNumberOfBlocks())
    for i in range(output.GetNumberOfBlocks()):
        name = output.GetMetaData(i).Get(vtk.vtkCompositeDataSet.NAME())
        block = output.GetBlock(i)
        if block is None:
            return 1
        print("block", i, name, block.GetNumberOfCells())
        for j in range(block.GetPointData().GetNumberOfArrays()):
            print("point_array", i, block.GetPointData().GetArrayName(j))
        for j in range(block.GetCellData().GetNumberOfArrays()):
            print("cell_array", i, block.GetCellData().GetArrayName(j))
    field = output.GetFieldData()
    for j in range(field.GetNumberOfArrays()):
        print("field", field.GetAbstractArray(j).GetName())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
