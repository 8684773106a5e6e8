<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>ObsPy's obspy.io.xseed version 1.5.2</Source>
  <Module>ObsPy 1.5.2</Module>
  <ModuleURI>https://www.obspy.org</ModuleURI>
  <Created>2026-12-17T14:37:16.764270Z</Created>
  <Network code="XX">
    <Station code="NS306">
      <Latitude unit="DEGREES">0.0</Latitude>
      <Longitude unit="DEGREES">0.0</Longitude>
      <Elevation unit="METERS">123456.0</Elevation>
      <Site>
        <Name/>
      </Site>
      <CreationDate>2026-12-17T14:37:16.763804Z</CreationDate>
      <Channel code="SHZ" startDate="2006-01-01T00:00:00.000000Z" locationCode="">
        <Latitude unit="DEGREES">0.0</Latitude>
        <Longitude unit="DEGREES">0.0</Longitude>
        <Elevation unit="METERS">123456.0</Elevation>
        <Depth unit="METERS">123456.0</Depth>
        <Response>
          <InstrumentSensitivity>
            <Value>22.0</Value>
            <Frequency>5.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>V</Name>
              <Description>Volts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>1.070401</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">5.0</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-8.443</Real>
                <Imaginary minusError="0.0" plusError="0.0">1.443</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-8.443</Real>
                <Imaginary minusError="0.0" plusError="0.0">-1.443</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>22.0</Value>
              <Frequency>5.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
