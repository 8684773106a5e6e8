<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>huddle make_fixtures.py</Source>
  <Module>ObsPy 1.5.1</Module>
  <ModuleURI>https://www.obspy.org</ModuleURI>
  <Created>2026-12-13T18:10:08.410832Z</Created>
  <Network code="XX">
    <Station code="HUD">
      <Latitude unit="DEGREES">35.0</Latitude>
      <Longitude unit="DEGREES">-106.0</Longitude>
      <Elevation unit="METERS">1500.0</Elevation>
      <Site>
        <Name>huddle</Name>
      </Site>
      <Channel code="HNZ" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="00">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>408000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>2147644.4960384127</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-1256.6370614359173</Real>
                <Imaginary>753.9822368615504</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-1256.6370614359173</Real>
                <Imaginary>-753.9822368615504</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1.02</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HN1" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="00">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>408000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>2147644.4960384127</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-1256.6370614359173</Real>
                <Imaginary>753.9822368615504</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-1256.6370614359173</Real>
                <Imaginary>-753.9822368615504</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1.02</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HN2" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="00">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">90.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>408000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>2147644.4960384127</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-1256.6370614359173</Real>
                <Imaginary>753.9822368615504</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-1256.6370614359173</Real>
                <Imaginary>-753.9822368615504</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1.02</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HNZ" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="10">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>392000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (HERTZ)</PzTransferFunctionType>
              <NormalizationFactor>36900.21952509226</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-150.0</Real>
                <Imaginary>120.0</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-150.0</Real>
                <Imaginary>-120.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>0.98</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.00108128376</NumeratorCoefficient>
              <NumeratorCoefficient>0.00250589502</NumeratorCoefficient>
              <NumeratorCoefficient>0.00380458449</NumeratorCoefficient>
              <NumeratorCoefficient>0.0035484870600000005</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00743109957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01672488909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.02285083836</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01911177783</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.03562930134</NumeratorCoefficient>
              <NumeratorCoefficient>0.0826999893</NumeratorCoefficient>
              <NumeratorCoefficient>0.1305891729</NumeratorCoefficient>
              <NumeratorCoefficient>0.16641259074</NumeratorCoefficient>
              <NumeratorCoefficient>0.17969460057</NumeratorCoefficient>
              <NumeratorCoefficient>0.16641259074</NumeratorCoefficient>
              <NumeratorCoefficient>0.1305891729</NumeratorCoefficient>
              <NumeratorCoefficient>0.0826999893</NumeratorCoefficient>
              <NumeratorCoefficient>0.03562930134</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01911177783</NumeratorCoefficient>
              <NumeratorCoefficient>-0.02285083836</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01672488909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00743109957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0035484870600000005</NumeratorCoefficient>
              <NumeratorCoefficient>0.00380458449</NumeratorCoefficient>
              <NumeratorCoefficient>0.00250589502</NumeratorCoefficient>
              <NumeratorCoefficient>0.00108128376</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HN1" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="10">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>392000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (HERTZ)</PzTransferFunctionType>
              <NormalizationFactor>36900.21952509226</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-150.0</Real>
                <Imaginary>120.0</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-150.0</Real>
                <Imaginary>-120.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>0.98</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.00108128376</NumeratorCoefficient>
              <NumeratorCoefficient>0.00250589502</NumeratorCoefficient>
              <NumeratorCoefficient>0.00380458449</NumeratorCoefficient>
              <NumeratorCoefficient>0.0035484870600000005</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00743109957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01672488909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.02285083836</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01911177783</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.03562930134</NumeratorCoefficient>
              <NumeratorCoefficient>0.0826999893</NumeratorCoefficient>
              <NumeratorCoefficient>0.1305891729</NumeratorCoefficient>
              <NumeratorCoefficient>0.16641259074</NumeratorCoefficient>
              <NumeratorCoefficient>0.17969460057</NumeratorCoefficient>
              <NumeratorCoefficient>0.16641259074</NumeratorCoefficient>
              <NumeratorCoefficient>0.1305891729</NumeratorCoefficient>
              <NumeratorCoefficient>0.0826999893</NumeratorCoefficient>
              <NumeratorCoefficient>0.03562930134</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01911177783</NumeratorCoefficient>
              <NumeratorCoefficient>-0.02285083836</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01672488909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00743109957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0035484870600000005</NumeratorCoefficient>
              <NumeratorCoefficient>0.00380458449</NumeratorCoefficient>
              <NumeratorCoefficient>0.00250589502</NumeratorCoefficient>
              <NumeratorCoefficient>0.00108128376</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HN2" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="10">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">90.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>392000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (HERTZ)</PzTransferFunctionType>
              <NormalizationFactor>36900.21952509226</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-150.0</Real>
                <Imaginary>120.0</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-150.0</Real>
                <Imaginary>-120.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>0.98</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.00108128376</NumeratorCoefficient>
              <NumeratorCoefficient>0.00250589502</NumeratorCoefficient>
              <NumeratorCoefficient>0.00380458449</NumeratorCoefficient>
              <NumeratorCoefficient>0.0035484870600000005</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00743109957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01672488909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.02285083836</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01911177783</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.03562930134</NumeratorCoefficient>
              <NumeratorCoefficient>0.0826999893</NumeratorCoefficient>
              <NumeratorCoefficient>0.1305891729</NumeratorCoefficient>
              <NumeratorCoefficient>0.16641259074</NumeratorCoefficient>
              <NumeratorCoefficient>0.17969460057</NumeratorCoefficient>
              <NumeratorCoefficient>0.16641259074</NumeratorCoefficient>
              <NumeratorCoefficient>0.1305891729</NumeratorCoefficient>
              <NumeratorCoefficient>0.0826999893</NumeratorCoefficient>
              <NumeratorCoefficient>0.03562930134</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01911177783</NumeratorCoefficient>
              <NumeratorCoefficient>-0.02285083836</NumeratorCoefficient>
              <NumeratorCoefficient>-0.01672488909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00743109957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0035484870600000005</NumeratorCoefficient>
              <NumeratorCoefficient>0.00380458449</NumeratorCoefficient>
              <NumeratorCoefficient>0.00250589502</NumeratorCoefficient>
              <NumeratorCoefficient>0.00108128376</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HHZ" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="20">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>600000000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>1835733.3906544358</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real>-0.03701</Real>
                <Imaginary>0.03701</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-0.03701</Real>
                <Imaginary>-0.03701</Imaginary>
              </Pole>
              <Pole number="2">
                <Real>-251.3</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-131.0</Real>
                <Imaginary>467.3</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-131.0</Real>
                <Imaginary>-467.3</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1500.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HH1" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="20">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>600000000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>1835733.3906544358</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real>-0.03701</Real>
                <Imaginary>0.03701</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-0.03701</Real>
                <Imaginary>-0.03701</Imaginary>
              </Pole>
              <Pole number="2">
                <Real>-251.3</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-131.0</Real>
                <Imaginary>467.3</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-131.0</Real>
                <Imaginary>-467.3</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1500.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HH2" startDate="2020-01-01T00:00:00.000000Z" endDate="2030-01-01T00:00:00.000000Z" locationCode="20">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">90.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>600000000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>1835733.3906544358</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real>-0.03701</Real>
                <Imaginary>0.03701</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-0.03701</Real>
                <Imaginary>-0.03701</Imaginary>
              </Pole>
              <Pole number="2">
                <Real>-251.3</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-131.0</Real>
                <Imaginary>467.3</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-131.0</Real>
                <Imaginary>-467.3</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1500.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HNZ" startDate="2010-01-01T00:00:00.000000Z" endDate="2019-12-31T00:00:00.000000Z" locationCode="00">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>1224000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>2147644.4960384127</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-1256.6370614359173</Real>
                <Imaginary>753.9822368615504</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-1256.6370614359173</Real>
                <Imaginary>-753.9822368615504</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>3.06</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HN1" startDate="2010-01-01T00:00:00.000000Z" endDate="2019-12-31T00:00:00.000000Z" locationCode="00">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>1224000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>2147644.4960384127</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-1256.6370614359173</Real>
                <Imaginary>753.9822368615504</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-1256.6370614359173</Real>
                <Imaginary>-753.9822368615504</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>3.06</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="HN2" startDate="2010-01-01T00:00:00.000000Z" endDate="2019-12-31T00:00:00.000000Z" locationCode="00">
        <Latitude unit="DEGREES">35.0</Latitude>
        <Longitude unit="DEGREES">-106.0</Longitude>
        <Elevation unit="METERS">1500.0</Elevation>
        <Depth unit="METERS">0.0</Depth>
        <Azimuth unit="DEGREES">90.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <SampleRate>50.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>1224000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>2147644.4960384127</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-1256.6370614359173</Real>
                <Imaginary>753.9822368615504</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-1256.6370614359173</Real>
                <Imaginary>-753.9822368615504</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>3.06</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>400000.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.1996606673</NumeratorCoefficient>
              <NumeratorCoefficient>0.1849028786</NumeratorCoefficient>
              <NumeratorCoefficient>0.145099081</NumeratorCoefficient>
              <NumeratorCoefficient>0.091888877</NumeratorCoefficient>
              <NumeratorCoefficient>0.0395881126</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0212353087</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0253898204</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0185832101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082567773</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039427634</NumeratorCoefficient>
              <NumeratorCoefficient>0.0042273161</NumeratorCoefficient>
              <NumeratorCoefficient>0.0027843278</NumeratorCoefficient>
              <NumeratorCoefficient>0.0012014264</NumeratorCoefficient>
              <NumeratorCoefficient>0.0</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.075</Delay>
              <Correction>0.075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
